# tests/cli/test_help.sh - each command's --help is printed from the option table its parser
# uses: every option the help lists is one the parser knows, and the defaults shown are the
# constants the code uses (x264 preset, CRF, the check size and baseline directory).
. tests/cli/lib.sh

# the option names of a command's help: the first word of each entry under "options:"
help_options() {
    $M "$1" --help | awk '/^options:/ { on = 1; next }
        on && /^  -/ { sub(/^  /, ""); sub(/,/, ""); print $1; if ($2 ~ /^--/) print $2 }'
}

for c in render sim check hash list eom lint; do
    opts=$(help_options $c)
    check "$c --help lists --help" sh -c "printf '%s\n' \"\$1\" | grep -qx -- --help" - "$opts"
    for o in $opts; do
        case "$o" in --help | -h) continue ;; esac
        # the option last, with no value: the parser either takes it or asks for its value;
        # check gets a scene that does not exist and its own baseline directory, so it does no work
        if [ "$c" = check ]; then
            $M check "$TMP/none.scene" --golden "$TMP/golden" "$o" > "$TMP/stdout" 2> "$TMP/stderr"
        else
            $M "$c" "$o" > "$TMP/stdout" 2> "$TMP/stderr"
        fi
        if grep -q "unknown option" "$TMP/stderr"; then
            bad "$c: $o in --help is an option of the parser" "$(head -c 200 "$TMP/stderr")"
        else
            ok "$c: $o in --help is an option of the parser"
        fi
    done
done

$M render --help > "$TMP/h.txt"
grep -q -- "--preset NAME .*(default: faster)" "$TMP/h.txt" && ok "render --help: x264 preset default is SINK_DEFAULT_PRESET (faster)" || bad "render --help: x264 preset default is SINK_DEFAULT_PRESET (faster)"
tr '\n' ' ' < "$TMP/h.txt" | tr -s ' ' | grep -q "(default: 18 for H.264, 32 for VP9)" && ok "render --help: CRF defaults 18 / 32" || bad "render --help: CRF defaults 18 / 32"
$M check --help > "$TMP/h.txt"
grep -q -- "--size WxH .*(default: 640x360)" "$TMP/h.txt" && ok "check --help: size default 640x360" || bad "check --help: size default 640x360"
grep -q -- "--golden DIR .*(default: tests/golden)" "$TMP/h.txt" && ok "check --help: baseline directory default" || bad "check --help: baseline directory default"
expect_exit 0 "-h is --help" $M sim -h
grep -q "usage: mechanim sim SCENE" "$TMP/stdout" && ok "-h prints the usage" || bad "-h prints the usage"
awk 'length($0) > 96' "$TMP/stdout" | grep -q . && bad "help lines fit 96 columns" || ok "help lines fit 96 columns"
