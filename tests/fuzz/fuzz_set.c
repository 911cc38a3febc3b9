/* fuzz_set.c - libFuzzer harness for --set overrides: the first byte picks one of two small
 * base scenes (a [system] one and a [lagrangian] one, written once to a file, small so that
 * each run is fast), the rest is up to 16 lines of "section.key=value" that scene_load applies.
 * No GL context. Build and run with `make fuzz`. */
#include "scene/scene.h"

#include "fuzz_scene.h"

#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char system_scene[] =
    "[scene]\ntitle = Orbit {ecc:.2f}\nsize = 640x360\n"
    "[system]\nname = kepler\nGM = 1\n"
    "[params]\na = 1\necc = 0.6\nk = 2\nw = sqrt(k)\n"
    "[initial]\nx = a*(1 - ecc)\ny = 0\nvx = 0\nvy = sqrt(GM/a*(1 + ecc)/(1 - ecc))\n"
    "[time]\nt1 = 2*pi\nsamples = 50\n"
    "[family.fan]\necc = 0.1, 0.5\ncolor = blue\nlabel = e = {ecc:.2g}\n"
    "[panel.orbit]\nkind = world\nx = x\ny = y\nxlim = -2, 2\n"
    "[panel.energy]\nkind = plot\nrect = 0.5, 0, 1, 1\nx = t\ny = vx*vx + vy*vy\n"
    "[overlay.c]\npanel = orbit\nrange = 0, 2*pi\nx = cos(s)\ny = sin(s)\n"
    "[label.t]\npanel = orbit\ntext = t = {t:.2f} s, k = {k:.1f}\n"
    "[shape.sun]\npanel = orbit\nkind = disc\nat = 0, 0\nradius = 0.05\n";

static const char lagrange_scene[] =
    "[scene]\ntitle = Spring\n"
    "[params]\nm = 1\nk = 16\nA = 0.3\n"
    "[lagrangian]\ncoords = x\nT = m*x'^2/2\nV = k*x^2/2\n"
    "[initial]\nx = A\nx' = 0\n"
    "[time]\nt1 = 2\nsamples = 50\n"
    "[family.block]\ncolor = blue\nlabel = x = {A:.2g} m\n"
    "[panel.world]\nkind = world\nx = x\ny = 0\n"
    "[shape.rod]\npanel = world\nkind = spring\nfrom = -1, 0\nto = x, 0\n";

/* The base scene's path (written on first use, renamed away from the shared input file). */
static const char *base_scene(int which)
{
    static char path[2][300];
    if (!path[which][0]) {
        const char *text = which ? lagrange_scene : system_scene;
        const char *tmp = fuzz_scene_file(text, strlen(text));
        if (!tmp)
            return NULL;
        snprintf(path[which], sizeof path[which], "%s.base%d.scene", tmp, which);
        if (rename(tmp, path[which]) != 0)
            return path[which][0] = 0, NULL;
    }
    return path[which];
}

#define MAX_SETS 16

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    const char *scene = base_scene(data[0] & 1);
    char *text = scene ? malloc(size) : NULL;
    if (!text)
        return 0;
    memcpy(text, data + 1, size - 1);
    text[size - 1] = 0;
    const char *sets[MAX_SETS];
    int n = 0;
    for (char *p = text; n < MAX_SETS && p;) {
        char *nl = strchr(p, '\n');
        if (nl)
            *nl = 0;
        sets[n++] = p;
        p = nl ? nl + 1 : NULL;
    }
    Scene *s = NULL;
    char err[1024];
    if (scene_load(&s, scene, sets, n, err, sizeof err) == 0)
        scene_free(&s);
    free(text);
    return 0;
}
