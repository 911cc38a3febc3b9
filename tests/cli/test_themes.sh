# tests/cli/test_themes.sh - themes and style files from the command line: --style for render,
# check and lint (not sim), the precedence of --set over it, one-line errors with exit 2 for
# bad style files, and every scene lint-clean under the dark and grey themes and the shipped
# styles of scenes/styles/.
. tests/cli/lib.sh

S=scenes/pendulum_phase.scene
DARK=scenes/styles/lecture-dark.style
PRINT=scenes/styles/print.style

# digest NAME.png: the decoded pixels' digest (mechanim hash's first column)
digest() { $M hash "$1" | cut -d' ' -f1; }

# --- render: the style file reaches the picture, --set still wins -------------------------
expect_exit 0 "render --style: exit 0" $M render $S --size 320x180 --style $DARK -o "$TMP/dark.png"
expect_exit 0 "render --set scene.theme=dark: exit 0" \
    $M render $S --size 320x180 --set scene.theme=dark -o "$TMP/set_dark.png"
expect_exit 0 "render default: exit 0" $M render $S --size 320x180 -o "$TMP/light.png"
expect_exit 0 "render --style with --set scene.theme=light: exit 0" \
    $M render $S --size 320x180 --style $PRINT --set scene.theme=light -o "$TMP/over.png"
check "--style changes the picture" [ "$(digest "$TMP/dark.png")" != "$(digest "$TMP/light.png")" ]
check "the dark and the light theme differ" \
    [ "$(digest "$TMP/set_dark.png")" != "$(digest "$TMP/light.png")" ]
check "--set scene.theme=light over a grey --style gives the light picture" \
    [ "$(digest "$TMP/over.png")" = "$(digest "$TMP/light.png")" ]
# the dark slide's corner pixel is the theme's background, #1e1e24
python3 - "$TMP/set_dark.png" > "$TMP/corner" << 'EOF'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
pos, idat = 8, b""
while pos < len(data):
    n, tag = struct.unpack(">I4s", data[pos:pos + 8])
    if tag == b"IDAT":
        idat += data[pos + 8:pos + 8 + n]
    pos += 12 + n
raw = zlib.decompress(idat)
# the first pixel of the first row, after its filter byte: every filter predicts it from zeros
print("%02x%02x%02x" % tuple(raw[1:4]))
EOF
check "dark: the corner pixel is the slide colour #1e1e24" [ "$(cat "$TMP/corner")" = 1e1e24 ]

# --- check and lint take it; sim does not --------------------------------------------------
# (against a copy of the baseline: a failing check writes its evidence beside it)
mkdir -p "$TMP/golden" && cp tests/golden/pendulum_phase.txt "$TMP/golden/"
expect_exit 1 "check --style: a dark picture differs from the light baseline" \
    $M check $S --style $DARK --golden "$TMP/golden"
grep -q "^FAIL pendulum_phase" "$TMP/stdout" && ok "check --style: the scene is named" ||
    bad "check --style: the scene is named" "$(head -c 300 "$TMP/stdout")"
expect_exit 0 "check --set scene.theme=light matches the baseline" \
    $M check $S --set scene.theme=light --golden "$TMP/golden"
expect_exit 0 "lint --style of a clean scene: exit 0" $M lint $S --style $DARK
expect_exit 2 "sim --style is not an option" $M sim $S --style $DARK -o "$TMP/out.csv"
stderr_has "sim --style: unknown option" "unknown option '--style'"

# --- errors: one line, exit 2, the style file's line, section and key ----------------------
printf '[scene]\ntheme = dark\ntitle = Course\n' > "$TMP/bad.style"
expect_exit 2 "--style with an unknown key: exit 2" $M render $S --style "$TMP/bad.style" -o "$TMP/out.png"
stderr_has "--style unknown key: file, line, section, key" "$TMP/bad.style:3: [scene] title: unknown key"
one_line "--style unknown key: one line"
check "--style unknown key: no output" [ ! -e "$TMP/out.png" ]
printf '[scene]\ntheme = sepia\n' > "$TMP/sepia.style"
expect_exit 2 "--style with a bad theme: exit 2" $M lint $S --style "$TMP/sepia.style"
stderr_has "--style bad theme: the choices" "$TMP/sepia.style:2: [scene] theme: expected light, dark or grey, not 'sepia'"
expect_exit 2 "--style of a missing file: exit 2" $M render $S --style "$TMP/none.style" -o "$TMP/out.png"
stderr_has "--style missing file: named" "--style $TMP/none.style: No such file or directory"
one_line "--style missing file: one line"
expect_exit 2 "--style twice: exit 2" $M render $S --style $DARK --style $PRINT -o "$TMP/out.png"
stderr_has "--style twice: said so" "--style given twice"
expect_exit 2 "--style without a value: exit 2" $M render $S --style
# a scene's [scene] style names a missing file: the scene's line
cp $S "$TMP/styled.scene"
sed -i 's|^\[scene\]$|[scene]\nstyle = course.style|' "$TMP/styled.scene"
expect_exit 2 "a scene's missing style file: exit 2" $M render "$TMP/styled.scene" -o "$TMP/out.png"
stderr_has "a scene's missing style file: the scene's line and the path" \
    "$TMP/styled.scene:7: [scene] style: cannot read style file '$TMP/course.style'"
# ... and found beside the scene, wherever mechanim runs
cp $DARK "$TMP/course.style"
MABS=$(cd "$(dirname "$M")" && pwd)/$(basename "$M")
(cd / && "$MABS" render "$TMP/styled.scene" --size 320x180 -o "$TMP/styled.png") > /dev/null 2>&1 &&
    ok "a scene's style file is found beside the scene" || bad "a scene's style file is found beside the scene"
check "the scene's style file gives the --style picture" \
    [ "$(digest "$TMP/styled.png")" = "$(digest "$TMP/dark.png")" ]
expect_exit 2 "--set scene.theme=sepia: exit 2" $M render $S --set scene.theme=sepia -o "$TMP/out.png"
stderr_has "--set scene.theme: named" "--set scene.theme: expected light, dark or grey, not 'sepia'"

# --- every scene lint-clean under the themes and the shipped styles ------------------------
# (the still only: a theme changes colours, not where things go, and test_lint.sh checks the
# frames of the same layout in the light theme)
for theme in dark grey; do
    for size in 1280x720 960x540 640x360; do
        $M lint --size $size --frames 0 --set scene.theme=$theme scenes/*.scene > "$TMP/all" 2>/dev/null # warnings of what a small size leaves out are not findings
        rc=$?
        [ $rc -eq 0 ] && [ ! -s "$TMP/all" ] && ok "every scene is lint-clean in $theme at $size" ||
            bad "every scene is lint-clean in $theme at $size (exit $rc)" "$(head -c 600 "$TMP/all")"
    done
done
for style in scenes/styles/*.style; do
    $M lint --style "$style" scenes/*.scene > "$TMP/all" 2>&1
    rc=$?
    [ $rc -eq 0 ] && [ ! -s "$TMP/all" ] && ok "every scene is lint-clean with $style" ||
        bad "every scene is lint-clean with $style (exit $rc)" "$(head -c 600 "$TMP/all")"
done
# 4:3 slides: a 16:9 scene rendered at 1024x768 scales its layout to the canvas
$M lint --size 1024x768 scenes/*.scene > "$TMP/all" 2>&1
rc=$?
[ $rc -eq 0 ] && [ ! -s "$TMP/all" ] && ok "every scene is lint-clean at 4:3 (1024x768)" ||
    bad "every scene is lint-clean at 4:3 (1024x768) (exit $rc)" "$(head -c 600 "$TMP/all")"
