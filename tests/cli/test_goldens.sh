# tests/cli/test_goldens.sh - golden checks of every scene in each layer, then proof that they
# can fail.
#   No false failure: every scene passes on both Mesa software drivers through both context
#   backends with the approved digests (the strict layer); with the digests removed (a user's
#   unknown renderer: the fuzzy layer), also under GALLIUM_NOSSE=1 and LP_NUM_THREADS=1; and
#   with --layer drawlist while no GL driver can load at all.
#   Detection: each deliberate change is caught by the full check (digests held), by the
#   figure's record alone, and the pixel changes also by the fuzzy layer alone; a failure
#   leaves the actual and diff images next to the baseline and says what changed in words.
. tests/cli/lib.sh

cp -r tests/golden "$TMP/golden"
mkdir "$TMP/nodigest"
for f in tests/golden/*.txt; do grep -v '^exact ' "$f" > "$TMP/nodigest/${f##*/}"; done
nscenes=$(ls scenes/*.scene | wc -l)

# run_all NAME GOLDEN-DIR [ENV...] -- [CHECK ARGS...]: every scene passes, one ok line each.
run_all() {
    name=$1
    dir=$2
    shift 2
    envs=""
    while [ "$1" != "--" ]; do envs="$envs $1"; shift; done
    shift
    # shellcheck disable=SC2086 # $envs holds VAR=value words on purpose
    env $envs $M check --golden "$dir" "$@" > "$TMP/check" 2>&1
    rc=$?
    while read -r verdict scene rest; do
        case "$verdict" in
        FAIL) bad "golden ${scene%:} ($name)" "$rest" ;;
        esac
    done < "$TMP/check"
    [ "$rc" -eq 0 ] && [ "$(grep -c '^ok' "$TMP/check")" -eq "$nscenes" ] &&
        ok "golden: all $nscenes scenes pass ($name)" ||
        bad "golden: all $nscenes scenes pass ($name)" "status $rc: $(grep -A3 FAIL "$TMP/check" | head -8)"
}

for b in ${MECHANIM_TEST_BACKENDS:-osmesa egl}; do
    for d in llvmpipe softpipe; do
        run_all "$b, $d, digests" "$TMP/golden" GALLIUM_DRIVER=$d -- --backend "$b"
    done
done
grep -q 'pixels exact' "$TMP/check" && ok "golden: a known renderer's pixels match exactly" ||
    bad "golden: a known renderer's pixels match exactly" "$(head -2 "$TMP/check")"
for d in llvmpipe softpipe; do
    run_all "$d, no digests" "$TMP/nodigest" GALLIUM_DRIVER=$d -- --layer pixels
done
run_all "llvmpipe, GALLIUM_NOSSE=1, no digests" "$TMP/nodigest" GALLIUM_NOSSE=1 -- --layer pixels
run_all "llvmpipe, LP_NUM_THREADS=1, digests" "$TMP/golden" LP_NUM_THREADS=1 --
# A driver name Mesa does not know makes any GL context fail (OSMesa even crashes): the
# figure's record is checked without one.
run_all "figure records, no GL driver" "$TMP/golden" GALLIUM_DRIVER=no-such-driver -- --layer drawlist

# detect LAYER DIR SCENE NAME --set ...: the check fails with status 1 (and, for the pixel
# layers, leaves the actual and diff images).
detect() {
    layer=$1
    dir=$2
    scene=$3
    name=$4
    shift 4
    rm -f "$dir/"*.actual.png "$dir/"*.diff.png
    $M check "scenes/$scene.scene" --golden "$dir" --layer "$layer" "$@" > "$TMP/check" 2>&1
    rc=$?
    [ "$rc" -eq 1 ] && ok "golden ($layer) detects $name" ||
        bad "golden ($layer) detects $name" "status $rc: $(head -3 "$TMP/check")"
    if [ "$layer" != drawlist ]; then
        [ -s "$dir/$scene.actual.png" ] && [ -s "$dir/$scene.diff.png" ] &&
            ok "golden ($layer) writes actual and diff images for $name" ||
            bad "golden ($layer) writes actual and diff images for $name"
    fi
}

# changes of the figure's content: the full check on each driver, with the digests and without,
# and the record alone catch each
detect_content() {
    c_scene=$1 # not scene and name: detect sets those
    c_name=$2
    shift 2
    detect all "$TMP/golden" "$c_scene" "$c_name" "$@"
    detect all "$TMP/nodigest" "$c_scene" "$c_name, no digests" "$@" # a renderer they do not hold
    detect drawlist "$TMP/golden" "$c_scene" "$c_name" "$@"
    GALLIUM_DRIVER=softpipe $M check "scenes/$c_scene.scene" --golden "$TMP/golden" "$@" > "$TMP/check" 2>&1
    rc=$?
    [ "$rc" -eq 1 ] && ok "golden (all, softpipe) detects $c_name" ||
        bad "golden (all, softpipe) detects $c_name" "status $rc: $(head -3 "$TMP/check")"
}
detect_content kepler_orbit "a 2 % parameter change, world panel (eccentricity)" --set params.ecc=0.612
detect_content oscillator_damped "a 2 % parameter change, plot panel (w0)" --set system.w0=2.04
detect_content pendulum_phase "a 2 % parameter change, phase portrait (g)" --set system.g=9.996
detect_content oscillator_forced "a line width 1.5 -> 2" --set overlay.amp_upper.width=2
detect_content oscillator_forced "a dash removed" --set overlay.amp_upper.dash=0,0
detect_content kepler_orbit "a one-character label change" "--set" "label.clock.text=t = {t/T:.2f} Ts"
detect_content kepler_orbit "a label moved by 2 % of its panel" "--set" "label.clock.at=0.04, 0.02"
detect_content pendulum_phase "swapped colours" --set family.librations.color=orange --set family.rotations.color=blue
detect_content kepler_orbit "a flip (the orbit mirrored)" "--set" "initial.vy=-sqrt(GM/a*(1 + ecc)/(1 - ecc))"
detect_content kepler_orbit "a trail cut by 10 %" --set panel.orbit.trail=0.54*T
detect_content oscillator_damped "t1 cut by 10 %" --set time.t1=10.8
detect_content kepler_orbit "a missing body (planet radius 0)" --set panel.orbit.body_radius=0
detect_content pendulum_phase "a missing title" --set scene.title=
detect_content incline_projectile "a missing trajectory (one elevation fewer)" "--set" "family.fan.alpha=30*deg, 40*deg, 70*deg, 70*deg"

# pixel changes: the fuzzy layer alone (no digests) catches each, on both drivers
for d in llvmpipe softpipe; do
    export GALLIUM_DRIVER=$d
    detect pixels "$TMP/nodigest" kepler_orbit "a 2 % eccentricity change ($d)" --set params.ecc=0.612
    detect pixels "$TMP/nodigest" kepler_orbit "a line 1 px wider ($d)" --set family.planet.width=4.5
    detect pixels "$TMP/nodigest" oscillator_damped "t1 cut by 10 % ($d)" --set time.t1=10.8
done
unset GALLIUM_DRIVER

# the words of a record difference
$M check scenes/kepler_orbit.scene --golden "$TMP/golden" "--set" "label.clock.text=t = {t/T:.2f} Ts" > "$TMP/check" 2>&1
grep -qF "text 't = 3.00 T' became 't = 3.00 Ts'" "$TMP/check" && ok "golden says which label changed" ||
    bad "golden says which label changed" "$(head -3 "$TMP/check")"
$M check scenes/oscillator_forced.scene --golden "$TMP/golden" --set overlay.amp_upper.width=2 > "$TMP/check" 2>&1
grep -q "width 0.75 -> 1 px" "$TMP/check" && ok "golden says which width changed" ||
    bad "golden says which width changed" "$(head -3 "$TMP/check")"

# baselines stay small: at most 8 KB each, and the format is versioned
big=$(for f in tests/golden/*.txt; do [ "$(wc -c < "$f")" -le 8192 ] || echo "${f##*/}"; done)
[ -z "$big" ] && ok "golden baselines are at most 8 KB each" || bad "golden baselines are at most 8 KB each" "$big"
# a third renderer (llvmpipe without SSE has its own fingerprint) is added, the others kept,
# and the files stay within 8 KB
cp -r tests/golden "$TMP/three"
GALLIUM_NOSSE=1 $M check --update --golden "$TMP/three" > /dev/null 2>&1
n3=$(cat "$TMP/three"/*.txt | grep -c '^exact ')
big=$(for f in "$TMP/three"/*.txt; do [ "$(wc -c < "$f")" -le 8192 ] || echo "${f##*/}"; done)
[ "$n3" -eq $((3 * nscenes)) ] && [ -z "$big" ] &&
    ok "golden baselines with three renderers each stay within 8 KB" ||
    bad "golden baselines with three renderers each stay within 8 KB" "$n3 exact lines; over 8 KB: $big"
printf 'mechanim-golden 1\nscene kepler_orbit\n' > "$TMP/golden/kepler_orbit.txt"
$M check scenes/kepler_orbit.scene --golden "$TMP/golden" > "$TMP/check" 2>&1
grep -q "older format.*golden-update" "$TMP/check" && ok "golden refuses an old baseline and says how to re-record" ||
    bad "golden refuses an old baseline and says how to re-record" "$(head -2 "$TMP/check")"

# the report for people and the JUnit XML for CI systems, on a failing check
# (the baseline is edited, as if the label had read 't = 3.00 Ts' when it was recorded)
cp tests/golden/pendulum_phase.txt "$TMP/golden/"
sed 's/^t \(.*\) t = 3.00 T$/t \1 t = 3.00 Ts/' tests/golden/kepler_orbit.txt > "$TMP/golden/kepler_orbit.txt"
$M check scenes/kepler_orbit.scene scenes/pendulum_phase.scene --golden "$TMP/golden" --report "$TMP/report" \
    --junit "$TMP/junit.xml" > "$TMP/check" 2>&1
rc=$?
[ "$rc" -eq 1 ] && ok "golden report: the failing check exits 1" || bad "golden report: the failing check exits 1" "status $rc"
for f in index.html summary.txt kepler_orbit.expected.png kepler_orbit.actual.png kepler_orbit.diff.png; do
    [ -s "$TMP/report/$f" ] && ok "golden report writes $f" || bad "golden report writes $f"
done
grep -qF "&#39;t = 3.00 Ts&#39; became &#39;t = 3.00 T&#39;" "$TMP/report/index.html" && grep -q 'src="kepler_orbit.actual.png"' "$TMP/report/index.html" &&
    ok "golden report page shows the pictures and what changed" || bad "golden report page shows the pictures and what changed"
grep -q "^FAILED  *kepler_orbit" "$TMP/report/summary.txt" && grep -q "^passed  *pendulum_phase" "$TMP/report/summary.txt" &&
    ok "golden report summary lists each scene" || bad "golden report summary lists each scene" "$(head -4 "$TMP/report/summary.txt")"
if command -v python3 > /dev/null 2>&1; then
    python3 - "$TMP/junit.xml" > "$TMP/junit.out" 2>&1 << 'PY'
import sys, xml.dom.minidom
d = xml.dom.minidom.parse(sys.argv[1])
s = d.getElementsByTagName("testsuite")[0]
cases = d.getElementsByTagName("testcase")
fails = d.getElementsByTagName("failure")
assert s.getAttribute("tests") == "2" and s.getAttribute("failures") == "1", s.toxml()[:200]
assert len(cases) == 2 and len(fails) == 1 and "became" in fails[0].firstChild.data
PY
    [ $? -eq 0 ] && ok "golden JUnit XML parses, with one failure of two" || bad "golden JUnit XML parses, with one failure of two" "$(cat "$TMP/junit.out")"
fi

# the self-test: standard changes, each caught by some layer of the shipped baselines
$M check --self-test scenes/kepler_orbit.scene scenes/incline_projectile.scene > "$TMP/self" 2>&1
rc=$?
[ "$rc" -eq 0 ] && ok "golden self-test: every change caught (exit 0)" || bad "golden self-test: every change caught (exit 0)" "status $rc: $(head -4 "$TMP/self")"
[ "$(grep -c 'record caught' "$TMP/self")" -ge 10 ] && grep -Eq "(system|params)\.[A-Za-z_0-9]* \+2 %" "$TMP/self" &&
    ok "golden self-test reports each change and the parameter it changed" ||
    bad "golden self-test reports each change and the parameter it changed" "$(head -8 "$TMP/self")"
# against a baseline the scene no longer matches, the self-test refuses with one line and
# exit 2 (it once freed the scene before naming it in that line: a crash)
mkdir -p "$TMP/stale"
sed 's/^\(t .*\)Kepler orbit:/\1Kepler orbits:/' tests/golden/kepler_orbit.txt > "$TMP/stale/kepler_orbit.txt"
$M check --self-test --golden "$TMP/stale" scenes/kepler_orbit.scene > "$TMP/self" 2>&1
rc=$?
[ "$rc" -eq 2 ] && grep -q "kepler_orbit does not match .*the self-test needs a passing baseline" "$TMP/self" &&
    ok "golden self-test on a stale baseline: exit 2, one line" ||
    bad "golden self-test on a stale baseline: exit 2, one line" "status $rc: $(head -3 "$TMP/self")"
