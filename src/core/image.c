/* image.c - allocation and the one bottom-up to top-down flip of the project. */
#include "core/image.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

int image_alloc(Image *img, int width, int height)
{
    memset(img, 0, sizeof *img);
    if (width <= 0 || height <= 0)
        return -EINVAL;
    img->rgba = calloc((size_t)width * (size_t)height, 4);
    if (!img->rgba)
        return -ENOMEM;
    img->width = width;
    img->height = height;
    img->stride = 4 * width;
    return 0;
}

void image_free(Image *img)
{
    free(img->rgba);
    memset(img, 0, sizeof *img);
}

void image_copy_flipped_from_bottom_up(Image *dst, const uint8_t *bottom_up_rgba)
{
    size_t row_bytes = (size_t)dst->width * 4;
    for (int y = 0; y < dst->height; y++) {
        const uint8_t *src = bottom_up_rgba + (size_t)(dst->height - 1 - y) * row_bytes;
        memcpy(image_row(dst, y), src, row_bytes);
    }
}
