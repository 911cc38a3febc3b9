#!/bin/sh
# tests/run.sh - the test runner of `make test`: every unit-test binary (argument list), the
# renderer tests per backend and Mesa driver, then the shell suites in tests/cli/. Each test
# prints "PASS: name" or "FAIL: name"; a program that exits non-zero without a FAIL line counts
# as one failure. The last line is "N passed, N failed". MECHANIM names the CLI binary (default
# ./mechanim) and MECHANIM_LOG the log (default build/test-log.txt): `make sanitize` sets both.
cd "$(dirname "$0")/.." || exit 2
pass=0
fail=0
MECHANIM=${MECHANIM:-./mechanim}
export MECHANIM
log=${MECHANIM_LOG:-build/test-log.txt}
mkdir -p "$(dirname "$log")"
: > "$log"

# run LABEL COMMAND...: run one test program and count its PASS/FAIL lines.
run() {
    label=$1
    shift
    out=$("$@" 2>&1)
    rc=$?
    printf '== %s\n%s\n' "$label" "$out" >> "$log"
    p=$(printf '%s\n' "$out" | grep -c '^PASS')
    f=$(printf '%s\n' "$out" | grep -c '^FAIL')
    printf '%s\n' "$out" | grep -A3 '^FAIL' | sed "s|^|  [$label] |"
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        echo "  [$label] FAIL: exited with status $rc"
        f=1
    fi
    printf '%-40s %4d passed, %d failed\n' "$label" "$p" "$f"
    pass=$((pass + p))
    fail=$((fail + f))
}

# a build without OSMesa (Mesa >= 25.1) tests the EGL backend only, and says so
if "$MECHANIM" --version | grep -q osmesa; then
    backends="osmesa egl"
else
    backends="egl"
    echo "note: built without OSMesa: testing the EGL backend only"
fi
export MECHANIM_TEST_BACKENDS="$backends"
for t in "$@"; do
    case "$t" in
    */test_render)
        for b in $backends; do
            run "render ($b, llvmpipe)" env GALLIUM_DRIVER=llvmpipe "$t" "$b"
            run "render ($b, softpipe)" env GALLIUM_DRIVER=softpipe "$t" "$b"
        done
        ;;
    *) run "$(basename "$t")" "$t" ;;
    esac
done
for s in tests/cli/test_*.sh; do
    run "$(basename "$s" .sh)" sh "$s"
done
echo "(full output in $log)"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
