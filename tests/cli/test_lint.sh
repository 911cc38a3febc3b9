# tests/cli/test_lint.sh - `mechanim lint`: a clean scene passes quietly, a scene with a known
# fault gets one line naming it and exit 1, bad input exit 2. The defect classes themselves are
# tested on purpose-made draw lists in tests/unit/test_lint.c.
. tests/cli/lib.sh

expect_exit 0 "lint of a clean scene: exit 0" $M lint scenes/kepler_orbit.scene
check "lint of a clean scene prints nothing" test ! -s "$TMP/stdout"
# kepler_conics with its circle in sky blue beside the blue ellipse: the pair the review could
# not tell apart, keyed by colour in a legend box (legend = best; with legend = curves each name
# stands beside its own curve)
SKY="--set family.circle.color=sky --set panel.radius.legend=best"
expect_exit 1 "lint of kepler_conics with a sky circle: exit 1" $M lint scenes/kepler_conics.scene $SKY
grep -q "^scenes/kepler_conics.scene: panel 2: legend: legend entries 'e = 0: circle' and 'ellipse, e = 0.4.*too close" "$TMP/stdout" &&
    ok "lint names the too-close pair with scene, panel and role" ||
    bad "lint names the too-close pair" "$(head -c 300 "$TMP/stdout")"
sed 's/^legend = curves$/legend = best/; s/^color = black$/color = sky/' scenes/kepler_conics.scene \
    > "$TMP/conics_sky.scene"
expect_exit 1 "lint of several scenes: exit 1 when one has a finding" \
    $M lint scenes/kepler_orbit.scene "$TMP/conics_sky.scene"
# labels put over the data are moved clear of it (visual/place.c): oscillator_forced's two
# labels set at 10 %, 45-50 % of the x(t) panel lie on the transient's swings
OVER="--set label.phase.at=0.1,0.45 --set label.transient.at=0.1,0.5"
for size in 1280x720 960x540 640x360; do
    expect_exit 0 "labels set over the data are moved clear of it at $size" \
        $M lint scenes/oscillator_forced.scene $OVER --size $size
done
# Every scene is lint-clean at the slide sizes 1280x720 and 960x540, at 640x360 (the golden-test
# size) and at 480x270 (where the layout leaves some legends and notes out, with warnings).
for size in 1280x720 960x540 640x360 480x270; do
    $M lint --size $size scenes/*.scene > "$TMP/all" 2>/dev/null
    rc=$?
    [ $rc -eq 0 ] && [ ! -s "$TMP/all" ] && ok "every scene is lint-clean at $size" ||
        bad "every scene is lint-clean at $size (exit $rc)" "$(head -c 600 "$TMP/all")"
done
expect_exit 2 "lint of a missing scene: exit 2" $M lint "$TMP/none.scene"
one_line "lint of a missing scene: one line"
expect_exit 2 "lint with no scene: exit 2" $M lint
expect_exit 2 "lint with a bad --size: exit 2" $M lint scenes/kepler_orbit.scene --size 0x0
# frames of the animation are linted too (the purpose-made cases are in test_lint.c)
expect_exit 0 "lint of the still only (--frames 0): exit 0" $M lint scenes/rolling_incline.scene --frames 0
expect_exit 2 "lint with too many frames: exit 2" $M lint scenes/kepler_orbit.scene --frames 101
one_line "lint with too many frames: one line"
# No figure text is set below 9 px at any size (visual/figure_int.h, FIGURE_MIN_TEXT_PX): with
# font_size 8, the 6 px of 960x540 and the 4 px of 640x360 are raised to it, so the lint's
# minimum-size rule (tested on purpose-made draw lists in test_lint.c) finds nothing.
for size in 960x540 640x360; do
    $M lint scenes/kepler_orbit.scene --set scene.font_size=8 --size $size > "$TMP/small" 2>&1
    grep -q "glyphs of" "$TMP/small" && bad "font_size 8 at $size: no text below 9 px" "$(head -c 300 "$TMP/small")" ||
        ok "font_size 8 at $size: no text below 9 px"
done
# At a size too small for every text at 9 px the layout leaves things out, with one warning
# each on stderr, and the figure stays clean (foucault_pendulum's notes at 480x270).
$M lint scenes/foucault_pendulum.scene --size 480x270 > "$TMP/out" 2> "$TMP/err"
rc=$?
[ $rc -eq 0 ] && [ ! -s "$TMP/out" ] && ok "foucault_pendulum at 480x270: clean" || bad "foucault_pendulum at 480x270: clean (exit $rc)" "$(head -c 300 "$TMP/out")"
grep -q "^mechanim: warning: scenes/foucault_pendulum.scene: \[label.spin\] left out: no room for it at 480x270" "$TMP/err" &&
    ok "foucault_pendulum at 480x270: a warning names the label left out" ||
    bad "foucault_pendulum at 480x270: a warning names the label left out" "$(head -c 300 "$TMP/err")"
$M render scenes/foucault_pendulum.scene --size 480x270 -o "$TMP/c.png" 2> "$TMP/err"
grep -q "warning: scenes/foucault_pendulum.scene: \[label.spin\] left out" "$TMP/err" &&
    ok "render prints the same warning" || bad "render prints the same warning" "$(head -c 300 "$TMP/err")"
$M render scenes/foucault_pendulum.scene --size 1280x720 -o "$TMP/c.png" 2> "$TMP/err"
[ ! -s "$TMP/err" ] && ok "foucault_pendulum at 1280x720: nothing left out, no warning" ||
    bad "foucault_pendulum at 1280x720: no warning" "$(head -c 300 "$TMP/err")"
