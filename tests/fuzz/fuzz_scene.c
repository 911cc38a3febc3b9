/* fuzz_scene.c - libFuzzer harness for the scene compiler: any text as a scene file through
 * scene_load (INI, values, scope, [lagrangian] derivation, panels, labels, shapes). No GL
 * context: nothing is rendered. Build and run with `make fuzz`. */
#include "scene/scene.h"

#include "fuzz_scene.h"

#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_scene_file(data, size);
    if (!path)
        return 0;
    Scene *s = NULL;
    char err[1024];
    if (scene_load(&s, path, NULL, 0, err, sizeof err) == 0)
        scene_free(&s);
    return 0;
}
