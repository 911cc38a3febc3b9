/* fuzz_scene.h - what the scene harnesses share: scene_load reads a file, so the input goes to
 * one file in /dev/shm (or $TMPDIR) that each run rewrites. */
#ifndef MECHANIM_FUZZ_SCENE_H
#define MECHANIM_FUZZ_SCENE_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Write data to this process's input file; its path, or NULL. */
static const char *fuzz_scene_file(const void *data, size_t size)
{
    static char path[256];
    if (!path[0]) {
        const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : getenv("TMPDIR");
        snprintf(path, sizeof path, "%s/mechanim-fuzz-%ld.scene", dir ? dir : "/tmp",
                 (long)getpid());
    }
    FILE *fp = fopen(path, "wb");
    if (!fp)
        return NULL;
    size_t n = fwrite(data, 1, size, fp);
    fclose(fp);
    return n == size ? path : NULL;
}

#endif
