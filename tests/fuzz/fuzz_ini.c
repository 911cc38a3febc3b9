/* fuzz_ini.c - libFuzzer harness for the INI reader (src/scene/ini.c): parse any text, look up
 * and override what it found, free. Build and run with `make fuzz`. */
#include "fuzz_input.h"
#include "scene/ini.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    if (!text)
        return 0;
    IniFile f;
    char err[512];
    if (inifile_parse(text, "fuzz.scene", &f, err, sizeof err) == 0) {
        /* every section and key it reports must be found again */
        for (int i = 0; i < f.n_entries; i++) {
            IniEntry *e = &f.entries[i];
            if (inifile_find_section(&f, f.sections[e->section].name) < 0 ||
                !inifile_find(&f, e->section, e->key))
                abort();
        }
        inifile_set(&f, "scene", "title", "fuzz");
        inifile_set(&f, f.n_sections ? f.sections[0].name : "x", "new", "1");
        inifile_free(&f);
    }
    free(text);
    return 0;
}
