# tests/cli/test_goldens.sh - golden-image checks of every scene through both context backends
# and both Mesa software drivers, then proof that the check can fail: a perturbed parameter, a
# missing element, swapped colours and a missing label are each detected, with the actual and
# diff images written next to the baseline.
. tests/cli/lib.sh

cp -r tests/golden "$TMP/golden"
nscenes=$(ls scenes/*.scene | wc -l)
configs=""
for b in ${MECHANIM_TEST_BACKENDS:-osmesa egl}; do configs="$configs $b:llvmpipe $b:softpipe"; done
for cfg in $configs; do
    backend=${cfg%%:*}
    driver=${cfg#*:}
    GALLIUM_DRIVER=$driver $M check --golden "$TMP/golden" --backend "$backend" > "$TMP/check" 2>&1
    rc=$?
    while read -r verdict name rest; do
        case "$verdict" in
        ok) ok "golden ${name%:} ($backend, $driver)" ;;
        FAIL) bad "golden ${name%:} ($backend, $driver)" "$rest" ;;
        esac
    done < "$TMP/check"
    [ "$rc" -eq 0 ] && ok "check exits 0 ($backend, $driver)" || bad "check exits 0 ($backend, $driver)" "status $rc: $(tail -3 "$TMP/check")"
    [ "$(grep -c '^ok' "$TMP/check")" -eq "$nscenes" ] && ok "check covers all $nscenes scenes ($backend, $driver)" || bad "check covers all scenes ($backend, $driver)"
done

# detect CHANGE-NAME SCENE --set ...: the check must fail with status 1 and leave evidence
detect() {
    name=$1
    scene=$2
    shift 2
    rm -f "$TMP/golden/"*.actual.png "$TMP/golden/"*.diff.png
    $M check "scenes/$scene.scene" --golden "$TMP/golden" "$@" > "$TMP/check" 2>&1
    rc=$?
    [ "$rc" -eq 1 ] && ok "detects $name" || bad "detects $name" "status $rc: $(head -2 "$TMP/check")"
    [ -s "$TMP/golden/$scene.actual.png" ] && [ -s "$TMP/golden/$scene.diff.png" ] &&
        ok "writes actual and diff images for $name" || bad "writes actual and diff images for $name"
}
detect "a perturbed eccentricity (0.6 -> 0.62)" kepler_orbit --set params.ecc=0.62
detect "a perturbed plane angle (20 -> 21 deg)" incline_projectile --set system.beta=21*deg
detect "a perturbed latitude (48.85 -> 45 deg)" foucault_pendulum --set system.lat=45*deg
detect "a missing body (planet radius 0)" kepler_orbit --set panel.orbit.body_radius=0
detect "a missing title" pendulum_phase --set scene.title=
detect "a missing legend" incline_projectile --set panel.view.legend=none
detect "swapped curve colours" pendulum_phase --set family.librations.color=orange --set family.rotations.color=blue
detect "a missing trajectory (one elevation fewer)" incline_projectile "--set" "family.fan.alpha=30*deg, 40*deg, 70*deg, 70*deg"
