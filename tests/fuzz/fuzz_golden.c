/* fuzz_golden.c - libFuzzer harness for golden baseline files (src/output/golden.c and the
 * figure's record, golden_record.c): read any bytes as a baseline; one that loads must compare
 * equal to itself and to its own copy through the record's text form. Build and run with
 * `make fuzz`. */
#include "output/golden.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0;
    FILE *f = fmemopen((void *)data, size, "r");
    if (!f)
        return 0;
    GoldenBaseline b;
    char err[512];
    if (golden_read(f, "fuzz.txt", &b, err, sizeof err) == 0) {
        GoldenRecordDiff d;
        if (golden_record_compare(&b.rec, &b.rec, &d) < 0 || d.n != 0)
            abort();
        GoldenRecord copy;
        if (golden_record_copy(&b.rec, &copy) == 0) {
            if (golden_record_compare(&b.rec, &copy, &d) < 0 || d.n != 0)
                abort();
            golden_record_free(&copy);
        }
        golden_baseline_free(&b);
    }
    fclose(f);
    return 0;
}
