/* fuzz_input.h - what the text harnesses share: libFuzzer's input is not NUL-terminated, so
 * each takes a terminated copy. */
#ifndef MECHANIM_FUZZ_INPUT_H
#define MECHANIM_FUZZ_INPUT_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* data as a malloc'd NUL-terminated string (free it), or NULL when out of memory. */
static inline char *fuzz_text(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (text) {
        memcpy(text, data, size);
        text[size] = 0;
    }
    return text;
}

#endif
