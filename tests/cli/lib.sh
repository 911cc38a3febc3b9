# tests/cli/lib.sh - helpers for the shell test suites: one "PASS: name" / "FAIL: name" line per
# check, as tests/run.sh counts them. Sourced, not run.
M=${MECHANIM:-./mechanim} # tests/run.sh exports MECHANIM (make sanitize: build-san/mechanim)
TMP=$(mktemp -d "${TMPDIR:-/tmp}/mechanim-test.XXXXXX")
trap 'rm -rf "$TMP"' EXIT

ok() { echo "PASS: $1"; }
bad() { echo "FAIL: $1${2:+: $2}"; }

# check NAME CONDITION-COMMAND...: PASS when the command succeeds.
check() {
    name=$1
    shift
    if "$@"; then ok "$name"; else bad "$name"; fi
}

# expect_exit CODE NAME COMMAND...: run it, keep stderr in $TMP/stderr, compare the status.
expect_exit() {
    code=$1
    name=$2
    shift 2
    "$@" > "$TMP/stdout" 2> "$TMP/stderr"
    rc=$?
    if [ "$rc" -eq "$code" ]; then ok "$name"; else bad "$name" "exit $rc, wanted $code: $(head -c 300 "$TMP/stderr")"; fi
}

# stderr_has NAME TEXT: the last command's stderr contains TEXT (fixed string).
stderr_has() {
    if grep -qF -- "$2" "$TMP/stderr"; then ok "$1"; else bad "$1" "stderr was: $(head -c 300 "$TMP/stderr")"; fi
}

# one_line NAME: the last command's stderr is exactly one line.
one_line() {
    n=$(wc -l < "$TMP/stderr")
    if [ "$n" -eq 1 ]; then ok "$1"; else bad "$1" "$n lines: $(head -c 300 "$TMP/stderr")"; fi
}
