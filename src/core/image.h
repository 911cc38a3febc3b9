/* image.h - an RGBA8 pixel buffer, the value passed from the renderer to the sinks.
 * Rows are stored top-down (row 0 is the top of the picture), 4 bytes per pixel in the
 * order R, G, B, A, with `stride` bytes between the starts of consecutive rows. */
#ifndef MECHANIM_IMAGE_H
#define MECHANIM_IMAGE_H

#include <stddef.h>
#include <stdint.h>

/* A plain value: whoever allocated `rgba` frees it (image_free for image_alloc'd ones). */
typedef struct Image {
    int width;     /* pixels */
    int height;    /* pixels */
    int stride;    /* bytes from one row to the next, >= 4 * width */
    uint8_t *rgba; /* top-down rows, straight (non-premultiplied) alpha */
} Image;

/* Allocate a zeroed width x height image with stride 4*width. Returns 0 or -ENOMEM.
 * Caller frees with image_free. */
int image_alloc(Image *img, int width, int height);

/* Free the pixels of an image_alloc'd image and zero the struct. Safe on a zeroed struct. */
void image_free(Image *img);

/* Pointer to the first byte of row y (0 = top). */
static inline uint8_t *image_row(const Image *img, int y)
{
    return img->rgba + (size_t)y * (size_t)img->stride;
}

/* Copy a bottom-up buffer (as glReadPixels returns it: row 0 at the bottom, tightly packed
 * RGBA) into `dst`, flipping it to top-down. dst must be src_width x src_height. */
void image_copy_flipped_from_bottom_up(Image *dst, const uint8_t *bottom_up_rgba);

#endif
