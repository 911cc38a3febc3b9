# tests/cli/test_messages.sh - error messages that say what is wrong: bad option values (whole
# numbers with overflow checks), --set syntax and long values, misspelt sections, a byte-order
# mark, bounded sample counts, eom's checks and the energy-drift guard of fixed-step runs. Each
# error is one line on stderr, exit status 2, and leaves no output file behind.
. tests/cli/lib.sh

# fails NAME TEXT COMMAND...: exit 2, TEXT on stderr, one line, no $TMP/out.* left behind.
fails() {
    f_name=$1
    f_text=$2
    shift 2
    rm -f "$TMP"/out.*
    expect_exit 2 "$f_name: exit 2" "$@"
    stderr_has "$f_name: message" "$f_text"
    one_line "$f_name: one line"
    if ls "$TMP"/out.* > /dev/null 2>&1; then bad "$f_name: no output" "$(ls "$TMP")"; else ok "$f_name: no output"; fi
}
S=scenes/pendulum_phase.scene

# --- integer options: whole numbers, range-checked, never wrapped ---------------------------
fails "--frames past INT_MAX" "--frames 0:99999999999: 99999999999 is out of range [0, 2147483647]" \
    $M render scenes/kepler_orbit.scene --frames 0:99999999999 -o "$TMP/out.mp4"
fails "--frames with a non-number" "--frames 3:1x: '1x' is not a whole number" \
    $M render scenes/kepler_orbit.scene --frames 3:1x -o "$TMP/out.mp4"
fails "--frames without a colon" "--frames: expected A:B" \
    $M render scenes/kepler_orbit.scene --frames 12 -o "$TMP/out.mp4"
fails "--size past INT_MAX" "--size: expected WIDTHxHEIGHT between 16x16 and 16384x16384, not '4294967616x200'" \
    $M render $S --size 4294967616x200 -o "$TMP/out.png"
fails "--size with trailing text" "not '320x200px'" $M render $S --size 320x200px -o "$TMP/out.png"
fails "--crf out of range" "--crf: 99 is out of range [1, 63]" $M render $S --crf 99 -o "$TMP/out.mp4"
fails "--crf not whole" "--crf: '1e1' is not a whole number" $M render $S --crf 1e1 -o "$TMP/out.mp4"
fails "--fps in hex" "--fps: '0x1E' is not a whole number" $M render $S --fps 0x1E -o "$TMP/out.mp4"
fails "--fps past INT_MAX" "--fps: 99999999999 is out of range [1, 240]" $M render $S --fps 99999999999 -o "$TMP/out.mp4"
fails "--duration nan" "--duration: 'nan' is not a number" $M render $S --duration nan -o "$TMP/out.mp4"
fails "--duration too long" "--duration must be in (0, 3600] s, not 1e9" $M render $S --duration 1e9 -o "$TMP/out.mp4"
fails "--scale inf" "--scale: 'inf' is not a number" $M render $S --scale inf -o "$TMP/out.png"
fails "sim --dt inf" "--dt: 'inf' is not a number" $M sim $S --dt inf -o "$TMP/out.csv"
fails "sim --dt 0" "--dt must be a positive number of seconds" $M sim $S --dt 0 -o "$TMP/out.csv"
fails "check --size" "--size: expected WIDTHxHEIGHT" $M check $S --size 99999999999x99999999999
expect_exit 0 "--frames 2:4 still works" $M render scenes/kepler_orbit.scene --size 160x90 --frames 2:4 -o "$TMP/seq/"
check "--frames 2:4 writes 2 frames" [ "$(ls "$TMP/seq" | wc -l)" -eq 2 ]

# --- --set: the syntax named, long values read whole ----------------------------------------
fails "--set without =" "--set foo.bar: expected SECTION.KEY=VALUE" $M render $S --set foo.bar -o "$TMP/out.png"
fails "--set without a section" "--set bar=1: expected SECTION.KEY=VALUE" $M render $S --set bar=1 -o "$TMP/out.png"
fails "--set of an unknown section" "pendulum_phase.scene: --set foo.bar: unknown section [foo]" \
    $M render $S --set foo.bar=1 -o "$TMP/out.png"
grep -qF ':0:' "$TMP/stderr" && bad "--set unknown section: no line 0" "$(cat "$TMP/stderr")" || ok "--set unknown section: no line 0"
fails "--set of a misspelt section" "--set sytem.l: unknown section [sytem]; did you mean [system]?" \
    $M render $S --set sytem.l=1 -o "$TMP/out.png"
# a value of 3000 characters: a number of 2800 digits, then a bad end; a cut value would parse
# differently (a long sum would do as well, but nests deeper than the expression limit)
long=$(python3 -c 'print("1." + "0" * 2800 + " + q")')
fails "a long --set value is read whole" "unknown name 'q'" $M render $S --set "system.l=$long" -o "$TMP/out.png"
long_ok=$(python3 -c 'print("2." + "0" * 2800)')
expect_exit 0 "a long valid --set value renders" $M render $S --size 160x90 --set "system.l=$long_ok" -o "$TMP/long.png"
fails "a long --set value is checked whole" "l = 1e+10 is out of range" \
    $M render $S --set "system.l=$(python3 -c 'print("1." + "0" * 1200 + " + 1e10")')" -o "$TMP/out.png"

# --- scene files: misspelt sections, a byte-order mark ---------------------------------------
base='[system]
name = pendulum
[time]
t1 = 1'
printf '%s\n[panle.orbit]\nkind = plot\n' "$base" > "$TMP/panle.scene"
fails "misspelt panel section" "panle.scene:5: unknown section [panle.orbit]; did you mean [panel.orbit]?" \
    $M render "$TMP/panle.scene" -o "$TMP/out.png"
printf '[sytem]\nname = pendulum\n[time]\nt1 = 1\n[panel.p]\nkind = plot\n' > "$TMP/sytem.scene"
fails "misspelt fixed section" "sytem.scene:1: unknown section [sytem]; did you mean [system]?" \
    $M render "$TMP/sytem.scene" -o "$TMP/out.png"
printf '%s\n[panel]\nkind = plot\n' "$base" > "$TMP/noname.scene"
fails "a panel without a name" "noname.scene:5: section [panel] needs a name: [panel.NAME]" \
    $M render "$TMP/noname.scene" -o "$TMP/out.png"
printf '%s\n[nonsense]\n[panel.p]\nkind = plot\n' "$base" > "$TMP/nonsense.scene"
fails "an unknown section" "nonsense.scene:5: unknown section [nonsense] (known: scene, system" \
    $M render "$TMP/nonsense.scene" -o "$TMP/out.png"
printf '\357\273\277%s\n[panel.p]\nkind = plot\n' "$base" > "$TMP/bom.scene"
expect_exit 0 "a scene with a UTF-8 byte-order mark renders" $M render "$TMP/bom.scene" --size 160x90 -o "$TMP/bom.png"
check "the byte-order mark scene wrote its picture" [ -s "$TMP/bom.png" ]
printf '\357\273\277[system]\nname = pendulum\nbogus = 1\n' > "$TMP/bom2.scene"
fails "a byte-order mark keeps line numbers" "bom2.scene:3: [system] bogus: unknown key" \
    $M render "$TMP/bom2.scene" -o "$TMP/out.png"
printf '%s\n[panel.p]\nkind = plot\n[label.x]\ntext = hi\n' "$base" > "$TMP/label.scene"
fails "a section that --set made names no line 0" "label.scene: [label.y] (made by --set) needs 'text'" \
    $M render "$TMP/label.scene" --set label.y.size=12 -o "$TMP/out.png"

# --- angle axes: the tick units and the unwrap period, named with file:line -------------------
printf '%s\n[panel.p]\nkind = plot\nyticks = degrees\n' "$base" > "$TMP/ticks.scene"
fails "a bad ticks value" "ticks.scene:7: [panel.p] yticks: expected auto, decimal, pi or deg, not 'degrees'" \
    $M render "$TMP/ticks.scene" -o "$TMP/out.png"
printf '%s\n[panel.p]\nkind = plot\nyunwrap = -180\n' "$base" > "$TMP/unwrap.scene"
fails "an unwrap period below zero" "unwrap.scene:7: [panel.p] yunwrap: the period must be positive, not -180" \
    $M render "$TMP/unwrap.scene" -o "$TMP/out.png"
printf '%s\n[panel.p]\nkind = plot\nxwrap = -pi, pi\nxunwrap = 2*pi\n' "$base" > "$TMP/both.scene"
fails "a wrap and an unwrap of one axis" "both.scene:8: [panel.p] xunwrap: xwrap folds the axis into a range and xunwrap unfolds it: give one" \
    $M render "$TMP/both.scene" -o "$TMP/out.png"
fails "--set of a bad ticks value" "--set panel.p.xticks: expected auto, decimal, pi or deg, not 'rad'" \
    $M render "$TMP/bom.scene" --set panel.p.xticks=rad -o "$TMP/out.png"
expect_exit 0 "xticks = deg and yunwrap = 2*pi render" $M render "$TMP/bom.scene" --size 160x90 \
    --set panel.p.xticks=deg --set panel.p.yunwrap=2*pi -o "$TMP/angles.png"

# --- eom makes the checks render makes, with the same message -------------------------------
q="'"
lag_scene() { # FILE PARAMS LAGRANGIAN-LINES INITIAL-LINES
    printf '[params]\n%s\n[lagrangian]\n%s\n[initial]\n%s\n[time]\nt1 = 1\n[panel.p]\nkind = plot\nx = t\ny = x\n' "$2" "$3" "$4" > "$1"
}
# same_as_render NAME TEXT FILE: render and eom both fail with the same one-line message
same_as_render() {
    fails "$1 (render)" "$2" $M render "$3" -o "$TMP/out.png"
    cp "$TMP/stderr" "$TMP/render.err"
    fails "$1 (eom)" "$2" $M eom "$3"
    cmp -s "$TMP/stderr" "$TMP/render.err" && ok "$1: eom says what render says" || bad "$1: eom says what render says" "$(cat "$TMP/stderr" "$TMP/render.err")"
    [ ! -s "$TMP/stdout" ] && ok "$1: eom prints no equations" || bad "$1: eom prints no equations"
}
lag_scene "$TMP/m0.scene" "m = 0
k = 4" "coords = x
T = m*x${q}^2/2
V = k*x^2/2" "x = 1
x$q = 0"
same_as_render "m = 0" "m0.scene: [lagrangian] the mass matrix is singular in coordinate(s) x at the start of run 1" "$TMP/m0.scene"
lag_scene "$TMP/cc.scene" "m = 1" "coords = x, y
T = m*(x${q}^2 + y${q}^2)/2
V = 0
constraints = x - 1, 2*x - 3" "x = 1
y = 0
x$q = 0
y$q = 0"
same_as_render "contradictory constraints" "cc.scene: [lagrangian] constraint 2 depends on the others (the constraints are redundant or contradictory) at the start of run 1" "$TMP/cc.scene"
lag_scene "$TMP/ltv.scene" "m = 1" "coords = x
L = m*x${q}^2/2
T = m*x${q}^2
V = 0" "x = 1
x$q = 0"
same_as_render "L with T and V" "ltv.scene:5: [lagrangian] L: give L, or T and V, not both (T is on line 6)" "$TMP/ltv.scene"
printf '[params]\nm = 0\n[lagrangian]\ncoords = x\nT = m*x%s^2/2\nV = x^2/2\n' "$q" > "$TMP/m0b.scene"
fails "eom without [initial]: m = 0" "m0b.scene: [lagrangian] the mass matrix is singular in coordinate(s) x (at a trial state: [initial] gives no start)" $M eom "$TMP/m0b.scene"
printf '[params]\nm = 1\n[lagrangian]\ncoords = r, th\nT = m*(r%s^2 + r^2*th%s^2)/2\nV = 0\n' "$q" "$q" > "$TMP/polar.scene"
expect_exit 0 "eom of polar coordinates (singular at r = 0 only) without [initial]" $M eom "$TMP/polar.scene"
for f in scenes/lagrange_*.scene; do
    expect_exit 0 "eom $f" $M eom "$f"
done

# --- bounded sample counts ------------------------------------------------------------------
fails "samples = 1e6" "kepler_orbit.scene: --set time.samples: samples must be in [16, 100000], not 1e+06" \
    $M render scenes/kepler_orbit.scene --size 320x180 --set time.samples=1e6 -o "$TMP/out.png"
fails "samples x runs" "--set time.samples: 90000 samples for each of 5 runs are 450000 curve points; at most 400000 in all (80000 samples per run)" \
    $M render scenes/incline_projectile.scene --size 320x180 --set time.samples=90000 -o "$TMP/out.png"
expect_exit 0 "samples = 100000 renders" $M render scenes/kepler_orbit.scene --size 320x180 --set time.samples=100000 -o "$TMP/many.png"
fails "sim --dt: rows of all runs bounded" "--dt 1e-07 gives 2.04e+08 rows for 5 run(s): at most 1e7" \
    $M sim scenes/incline_projectile.scene --dt 1e-7 -o "$TMP/out.csv"

# --- a fixed step through a singularity: the energy drift stops the run --------------------
# a radial fall from rest at r = 2 into the centre (zero angular momentum), E0 = -19.74
printf '[system]\nname = kepler\nGM = 4*pi^2\n[initial]\nx = 2\ny = 0\nvx = 0\nvy = 0\n[integrator]\nmethod = leapfrog\ndt = 1e-3\n[time]\nt1 = 3\n[panel.w]\nkind = world\n' > "$TMP/radial.scene"
for m in leapfrog rk4; do
    fails "$m through the centre" "radial.scene: kepler: conserved E drifted from -19.7392 to" \
        $M render "$TMP/radial.scene" --set integrator.method=$m --size 160x90 -o "$TMP/out.png"
    stderr_has "$m through the centre: names t, the drift, max_drift" "by t = 0.4"
    stderr_has "$m through the centre: suggests dp45 or a smaller dt" "$m's fixed step dt = 0.001 is too coarse here (a close approach or a singularity?): use method = dp45 or a smaller dt"
    fails "$m through the centre, sim" "conserved E drifted" \
        $M sim "$TMP/radial.scene" --set integrator.method=$m -o "$TMP/out.csv"
done
fails "dp45 through the centre" "radial.scene: kepler: step size underflow" \
    $M render "$TMP/radial.scene" --set integrator.method=dp45 --size 160x90 -o "$TMP/out.png"
expect_exit 0 "max_drift = 0 turns the check off" $M render "$TMP/radial.scene" --set integrator.max_drift=0 --size 160x90 -o "$TMP/off.png"
fails "max_drift out of range" "--set integrator.max_drift: must be in [0, 1] (0: no check), not 2" \
    $M render "$TMP/radial.scene" --set integrator.max_drift=2 --size 160x90 -o "$TMP/out.png"
# a damped oscillator's energy is not an invariant: a coarse rk4 step is not stopped
expect_exit 0 "damped oscillator with a coarse rk4 step renders" $M render scenes/oscillator_damped.scene \
    --set integrator.method=rk4 --set integrator.dt=0.5 --size 160x90 -o "$TMP/damped.png"
# the shipped scenes with fixed steps still render
for s in kepler_orbit rod_torque spring_input; do
    expect_exit 0 "$s renders with the drift check" $M render scenes/$s.scene --size 160x90 -o "$TMP/$s.png"
done

# the phase-portrait aids: only a plot panel takes them; equilibria need a planar system
fails "arrows on a world panel" "panel.orbit.arrows: only a plot panel takes arrows" \
    $M render scenes/kepler_orbit.scene --set panel.orbit.arrows=yes -o "$TMP/out.png"
fails "fixed_points of a four-state system" "fixed_points: needs a system of two state variables" \
    $M render scenes/kepler_orbit.scene --set panel.energy.fixed_points=yes -o "$TMP/out.png"
fails "fixed_points not yes or no" "fixed_points" \
    $M render $S --set panel.phase.fixed_points=maybe -o "$TMP/out.png"
# contours: a plot of a planar system, levels that are a count or a list, a conserved quantity
# where `yes` takes one, and panel axes linear in the state
fails "contours on a world panel" "panel.orbit.contours: only a plot panel takes contours" \
    $M render scenes/kepler_orbit.scene --set panel.orbit.contours=yes -o "$TMP/out.png"
fails "contours of a four-state system" "panel.energy.contours: needs a system of two state variables" \
    $M render scenes/kepler_orbit.scene --set panel.energy.contours=yes -o "$TMP/out.png"
fails "levels not a whole count" "panel.phase.levels: one value is a count of levels, a whole number from 0 to 40, not 2.5" \
    $M render $S --set panel.phase.levels=2.5 -o "$TMP/out.png"
fails "levels past the list's room" "panel.phase.levels: expected a count or a list of at most 16 levels" \
    $M render $S --set panel.phase.levels=1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17 -o "$TMP/out.png"
fails "levels without contours" "panel.phase.levels: levels needs contours" \
    $M render $S --set panel.phase.contours=no --set panel.phase.separatrix=no --set panel.phase.levels=4 -o "$TMP/out.png"
fails "label shown on no kind of picture" "label.stop.show: expected always, still or animation, not 'never'" \
    $M render scenes/atwood_double.scene --set label.stop.show=never -o "$TMP/out.png"
fails "level labels without contours" "[panel.phase] level_labels: level_labels needs contours (the levels they label)" \
    $M render $S --set panel.phase.contours=no --set panel.phase.separatrix=no -o "$TMP/out.png"
fails "contours of an unknown name" "panel.phase.contours: unknown name 'foo'" \
    $M render $S --set panel.phase.contours=foo -o "$TMP/out.png"
fails "contours = yes of a damped oscillator" "panel.phase.contours: oscillator conserves nothing with these parameters" \
    $M render scenes/oscillator_damped.scene --set panel.phase.contours=yes -o "$TMP/out.png"
fails "field not arrows" "panel.phase.field: expected arrows (or yes), streamlines or no, not 'quiver'" \
    $M render $S --set panel.phase.field=quiver -o "$TMP/out.png"
fails "field on a world panel" "panel.orbit.field: only a plot panel takes field" \
    $M render scenes/kepler_orbit.scene --set panel.orbit.field=arrows -o "$TMP/out.png"
fails "nullclines of a four-state system" "panel.energy.nullclines: needs a system of two state variables" \
    $M render scenes/kepler_orbit.scene --set panel.energy.nullclines=yes -o "$TMP/out.png"
fails "equilibria of an unknown parameter" "panel.phase.equilibria: pendulum has no parameter 'q'" \
    $M render $S --set panel.phase.equilibria=q,0,1 -o "$TMP/out.png"
fails "equilibria over a falling range" "panel.phase.equilibria: the range must be finite and rising, not 2 to 1" \
    $M render $S --set panel.phase.equilibria=g,2,1 -o "$TMP/out.png"
fails "equilibria without ylim" "panel.phase.equilibria: needs ylim" \
    $M render scenes/oscillator_damped.scene --set panel.phase.equilibria=w0,1,2 -o "$TMP/out.png"
fails "equilibria over a curved y" "panel.phase.equilibria: the panel's y must be linear in the coordinate theta" \
    $M render $S --set panel.phase.equilibria=g,1,2 --set panel.phase.y='theta^2' -o "$TMP/out.png"
fails "poincare period not positive" "panel.phase.poincare: the period must be a positive number of seconds, not -1" \
    $M render $S --set panel.phase.poincare=-1 -o "$TMP/out.png"
fails "poincare from outside the run" "panel.phase.poincare: FROM must be inside the run's time" \
    $M render $S --set panel.phase.poincare=1,99 -o "$TMP/out.png"
fails "poincare with too many points" "panel.phase.poincare: more than 20000 points" \
    $M render $S --set panel.phase.poincare=1e-6 -o "$TMP/out.png"
fails "poincare on a world panel" "panel.orbit.poincare: only a plot panel takes poincare" \
    $M render scenes/kepler_orbit.scene --set panel.orbit.poincare=1 -o "$TMP/out.png"
# parameter sweeps
R=scenes/resonance.scene
fails "sweep of an unknown name" "sweep.amplitude.vary: unknown name 'q'" \
    $M render $R --set sweep.amplitude.vary=q,0,1 -o "$TMP/out.png"
fails "sweep count out of range" "sweep.amplitude.count: count must be a whole number from 2 to 400, not 1" \
    $M render $R --set sweep.amplitude.count=1 -o "$TMP/out.png"
fails "sweep measure of an unknown kind" "sweep.amplitude.measure: expected 'KIND of EXPR'" \
    $M render $R --set "sweep.amplitude.measure=peak of x" -o "$TMP/out.png"
fails "sweep measure of a parameter" "sweep.amplitude.measure: measures an expression of t, the state and derived variables; 'c' is none of them" \
    $M render $R --set "sweep.amplitude.measure=amplitude of c" -o "$TMP/out.png"
fails "sweep measured after the end" "sweep.amplitude.after: after must be in [t0, t1)" \
    $M render $R --set sweep.amplitude.after=500 -o "$TMP/out.png"
fails "sweep over its own parameter" "sweep.amplitude.over: 'p' is the parameter that vary varies" \
    $M render $R --set sweep.amplitude.over=p,1,2 -o "$TMP/out.png"
# mechanism shapes: an arc needs two angles, a shape's family must exist, a body's label goes
# on a side that exists and needs a text
RI=scenes/rolling_incline.scene
fails "arc with one angle" "shape.theta.angles: expected from, to (rad)" \
    $M render $RI --set shape.theta.angles=1 -o "$TMP/out.png"
fails "shape of an unknown family" "shape.sphere.family: no [family.nope] section" \
    $M render $RI --set shape.sphere.family=nope -o "$TMP/out.png"
fails "label on no side" "shape.sphere.label_side: expected auto, right, left, above, below or inside" \
    $M render $RI --set shape.sphere.label_side=top -o "$TMP/out.png"
fails "label side with no label" "shape.plane.label_side: label_side needs a 'label'" \
    $M render $RI --set shape.plane.label_side=left -o "$TMP/out.png"
fails "a body's label shown on no kind of picture" "shape.sphere.label_show: expected always, still or animation, not 'never'" \
    $M render $RI --set shape.sphere.label_show=never -o "$TMP/out.png"
fails "label kept away from nothing" "shape.ring.label_away: label_away needs a 'label'" \
    $M render scenes/lagrange_ring.scene --set shape.ring.label_away=0,0 -o "$TMP/out.png"
fails "label kept away from a number" "shape.bead.label_away: expected x, y: the point the label keeps away from" \
    $M render scenes/lagrange_ring.scene --set shape.bead.label_away=0 -o "$TMP/out.png"
fails "label both fixed and kept away" "[shape.bead] label_away: give label_side or label_away, not both" \
    $M render scenes/lagrange_ring.scene --set shape.bead.label_side=left -o "$TMP/out.png"
fails "label shown with no label" "shape.plane.label_show: label_show needs a 'label'" \
    $M render $RI --set shape.plane.label_show=still -o "$TMP/out.png"
# mark_events: yes, no or the system's event names
fails "an event the system has not" "family.bob.mark_events: expected yes, no or event names (theta_max, theta_min), not 'apex'" \
    $M render scenes/spherical_pendulum.scene --set family.bob.mark_events=theta_max,apex -o "$TMP/out.png"
# shape kinds: the message lists every kind, dimension among them
fails "a shape of no kind" "shape.dim_X.kind: expected polygon, line, rod, spring, arrow, plane, dimension, disc, box, pivot, wheel or arc, not 'ruler'" \
    $M render scenes/wedge.scene --set shape.dim_X.kind=ruler -o "$TMP/out.png"
sed '/^to = -X, 1.06\*h$/d' scenes/wedge.scene > "$TMP/dim_noto.scene"
fails "a dimension with one end" "a dimension also needs 'to = x, y'" \
    $M render "$TMP/dim_noto.scene" -o "$TMP/out.png"
# aspect: equal or auto, on plots
fails "an unknown aspect" "panel.view.aspect: expected equal or auto" \
    $M render scenes/drag_projectile.scene --set panel.view.aspect=square -o "$TMP/out.png"
fails "aspect = equal on a world panel" "panel.lab.aspect: aspect = equal is for plots (a world panel is always so)" \
    $M render scenes/two_body.scene --set panel.lab.aspect=equal -o "$TMP/out.png"

# snapshots: times inside the run, on a world panel, at most 8
fails "a snapshot after the run" "panel.lab.snapshots: a snapshot must be inside the run's time, 0 to 6.28319 s, not 7" \
    $M render scenes/two_body.scene --set panel.lab.snapshots=1,7 -o "$TMP/out.png"
fails "too many snapshots" "panel.lab.snapshots: expected 1 to 8 comma-separated values" \
    $M render scenes/two_body.scene --set panel.lab.snapshots=1,1,1,1,1,1,1,1,1 -o "$TMP/out.png"
fails "snapshots on a plot" "snapshots: only a world panel takes snapshots" \
    $M render scenes/incline_block.scene --set panel.position.snapshots=1 -o "$TMP/out.png"
# small multiples: split by family or a parameter the runs have, columns only with multiples,
# at most 16 panels in all
DM=scenes/damping_multiples.scene
fails "multiples of an unknown name" "panel.phase.multiples: expected family or the name of a parameter, not 'zeta'" \
    $M render $DM --set panel.phase.multiples=zeta -o "$TMP/out.png"
fails "columns without multiples" "panel.phase.columns: columns is for a panel of small multiples (multiples = ...)" \
    $M render $S --set panel.phase.columns=2 -o "$TMP/out.png"
fails "columns out of range" "panel.phase.columns: columns must be a whole number from 1 to 16" \
    $M render $DM --set panel.phase.columns=2.5 -o "$TMP/out.png"
fails "multiples over too many panels" "panel.phase.multiples: more than 16 cells" \
    $M render $DM --set panel.phase.multiples=x --set family.under.x=1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21 --set family.under.v=0 -o "$TMP/out.png"
fails "contours over a curved axis" "panel.phase.contours: the panel's x and y must be independent and linear in the state variables" \
    $M render $S --set panel.phase.contours=E --set panel.phase.x='theta^2' -o "$TMP/out.png"

# a GALLIUM_DRIVER that OSMesa cannot load is a clear error, not a crash inside Mesa
if $M render --help | grep -q osmesa && [ "${MECHANIM_TEST_BACKENDS:-osmesa egl}" != egl ]; then
    GALLIUM_DRIVER=no-such-driver expect_exit 2 "an unknown GALLIUM_DRIVER fails cleanly (osmesa)" \
        $M render scenes/kepler_orbit.scene --backend osmesa --size 160x90 -o "$TMP/nodriver.png"
    stderr_has "the message names GALLIUM_DRIVER" "GALLIUM_DRIVER=no-such-driver is not a software driver"
    check "nothing is written for an unknown GALLIUM_DRIVER" test ! -e "$TMP/nodriver.png"
    unset GALLIUM_DRIVER # a prefix assignment to a function may outlive the call in sh
fi
