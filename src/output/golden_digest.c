/* golden_digest.c - the digests of golden baselines: a 128-bit FNV-1a of an image's size and
 * decoded RGBA rows (golden_digest), a 64-bit FNV-1a of a text (golden_text_hash). */
#include "output/golden.h"

#include <stdint.h>
#include <stdio.h>

/* A 128-bit FNV-1a state as four 32-bit limbs, least significant first. */
typedef struct Fnv128 {
    uint32_t w[4];
} Fnv128;

static void fnv128_init(Fnv128 *h)
{
    /* offset basis 0x6c62272e07bb014262b821756295c58d */
    h->w[3] = 0x6c62272eu;
    h->w[2] = 0x07bb0142u;
    h->w[1] = 0x62b82175u;
    h->w[0] = 0x6295c58du;
}

/* h = h * p mod 2^128 with the FNV prime p = 2^88 + 0x13b. */
static void fnv128_mul_prime(Fnv128 *h)
{
    uint32_t t[4];
    uint64_t carry = 0;
    /* h * 0x13b */
    for (int i = 0; i < 4; i++) {
        uint64_t v = (uint64_t)h->w[i] * 0x13bu + carry;
        t[i] = (uint32_t)v;
        carry = v >> 32;
    }
    /* + h << 88: the low 40 bits of h land in limbs 2 and 3 */
    uint64_t s2 = (uint64_t)t[2] + (uint32_t)(h->w[0] << 24);
    uint64_t s3 = (uint64_t)t[3] + (uint32_t)((h->w[1] << 24) | (h->w[0] >> 8)) + (s2 >> 32);
    h->w[0] = t[0];
    h->w[1] = t[1];
    h->w[2] = (uint32_t)s2;
    h->w[3] = (uint32_t)s3;
}

static void fnv128_bytes(Fnv128 *h, const uint8_t *p, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        h->w[0] ^= p[i];
        fnv128_mul_prime(h);
    }
}

static void fnv128_u32le(Fnv128 *h, uint32_t v)
{
    uint8_t b[4] = {(uint8_t)v, (uint8_t)(v >> 8), (uint8_t)(v >> 16), (uint8_t)(v >> 24)};
    fnv128_bytes(h, b, 4);
}

char *golden_digest(const Image *img, char out[33])
{
    Fnv128 h;
    fnv128_init(&h);
    fnv128_u32le(&h, (uint32_t)img->width);
    fnv128_u32le(&h, (uint32_t)img->height);
    for (int y = 0; y < img->height; y++)
        fnv128_bytes(&h, image_row(img, y), (size_t)img->width * 4);
    snprintf(out, 33, "%08lx%08lx%08lx%08lx", (unsigned long)h.w[3], (unsigned long)h.w[2],
             (unsigned long)h.w[1], (unsigned long)h.w[0]);
    return out;
}

char *golden_text_hash(const char *text, char out[17])
{
    uint64_t h = 0xcbf29ce484222325u;
    for (const unsigned char *p = (const unsigned char *)text; *p; p++) {
        h ^= *p;
        h *= 0x100000001b3u;
    }
    snprintf(out, 17, "%08lx%08lx", (unsigned long)(h >> 32), (unsigned long)(h & 0xffffffffu));
    return out;
}
