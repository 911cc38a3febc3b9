# tests/cli/test_lint.sh - `mechanim lint`: a clean scene passes quietly, a scene with a known
# fault gets one line naming it and exit 1, bad input exit 2. The defect classes themselves are
# tested on purpose-made draw lists in tests/unit/test_lint.c.
. tests/cli/lib.sh

expect_exit 0 "lint of a clean scene: exit 0" $M lint scenes/kepler_orbit.scene
check "lint of a clean scene prints nothing" test ! -s "$TMP/stdout"
# the review's kepler_conics: the Sun's label is overprinted by the orbits
expect_exit 1 "lint of kepler_conics: exit 1" $M lint scenes/kepler_conics.scene
grep -q "^scenes/kepler_conics.scene: panel 1: decoration: decoration 'Sun (focus)' covers the data" "$TMP/stdout" &&
    ok "lint names the overprinted Sun label with scene, panel and role" ||
    bad "lint names the overprinted Sun label" "$(head -c 300 "$TMP/stdout")"
expect_exit 1 "lint of several scenes: exit 1 when one has a finding" \
    $M lint scenes/kepler_orbit.scene scenes/kepler_conics.scene
expect_exit 2 "lint of a missing scene: exit 2" $M lint "$TMP/none.scene"
one_line "lint of a missing scene: one line"
expect_exit 2 "lint with no scene: exit 2" $M lint
expect_exit 2 "lint with a bad --size: exit 2" $M lint scenes/kepler_orbit.scene --size 0x0
# the minimum text size applies from 960x540 up: at font_size 8 the texts are 6 px there
$M lint scenes/kepler_orbit.scene --set scene.font_size=8 --size 960x540 > "$TMP/big" 2>&1
$M lint scenes/kepler_orbit.scene --set scene.font_size=8 --size 640x360 > "$TMP/small" 2>&1
grep -q "glyphs of" "$TMP/big" && ok "lint at 960x540 reports text below 9 px" || bad "lint at 960x540 reports small text" "$(head -c 300 "$TMP/big")"
grep -q "glyphs of" "$TMP/small" && bad "lint at 640x360 leaves the size rule out" || ok "lint at 640x360 leaves the size rule out"
