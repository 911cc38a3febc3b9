# tests/cli/test_cli.sh - the command line: help and version, listing, the CSV of `sim`, and bad
# input: each error is one line on stderr naming file, line and key, exit status 2, and no
# output file left behind.
. tests/cli/lib.sh

expect_exit 0 "--version exits 0" $M --version
grep -q '^mechanim [0-9].*GL backends: .*egl' "$TMP/stdout" && ok "--version prints the version" || bad "--version prints the version"
for c in render sim check hash list eom lint; do
    expect_exit 0 "$c --help exits 0" $M $c --help
    grep -q "usage: mechanim $c" "$TMP/stdout" && ok "$c --help prints usage" || bad "$c --help prints usage"
done
expect_exit 2 "no command: exit 2" $M
expect_exit 2 "unknown command: exit 2" $M frobnicate
stderr_has "unknown command named" "unknown command 'frobnicate'"

# list
expect_exit 0 "list exits 0" $M list
for s in kepler incline_projectile foucault pendulum kepler_orbit.scene pendulum_phase.scene; do
    grep -q "$s" "$TMP/stdout" && ok "list shows $s" || bad "list shows $s"
done
expect_exit 0 "list kepler exits 0" $M list kepler
grep -q 'GM .*default' "$TMP/stdout" && ok "list kepler shows GM with its default" || bad "list kepler shows GM"
expect_exit 2 "list of an unknown system: exit 2" $M list nosuch

# sim: header, exact sample times, events
expect_exit 0 "sim writes CSV" $M sim scenes/kepler_orbit.scene --dt 0.01 -o "$TMP/k.csv" --events "$TMP/ev.csv"
head -1 "$TMP/k.csv" | grep -q '^t,x,y,vx,vy,E,L' && ok "sim header names t, state, derived" || bad "sim header" "$(head -1 "$TMP/k.csv")"
n=$(($(wc -l < "$TMP/k.csv") - 1))
# 3 periods of 1 year every 0.01 yr: 301 samples
[ "$n" -eq 301 ] && ok "sim --dt 0.01 gives 301 rows" || bad "sim --dt 0.01 gives 301 rows" "$n"
sed -n 3p "$TMP/k.csv" | grep -q '^0.01,' && ok "sample times are exact" || bad "sample times are exact" "$(sed -n 3p "$TMP/k.csv" | cut -c1-40)"
grep -c '^periapsis' "$TMP/ev.csv" | grep -q '^[23]$' && ok "sim --events lists periapsis passages" || bad "sim --events" "$(head -3 "$TMP/ev.csv")"
expect_exit 0 "sim to stdout" $M sim scenes/incline_projectile.scene
grep -q '^optimum:1,' "$TMP/stdout" && ok "sim names the runs of families" || bad "sim names the runs of families"

# bad scenes: one line, file:line, exit 2, no output
mk() { printf '%s\n' "$@" > "$TMP/bad.scene"; }
base='[system]
name = pendulum
[time]
t1 = 1
[panel.p]
kind = plot'
bad_case() { # NAME EXPECTED-TEXT
    rm -f "$TMP/out.png"
    expect_exit 2 "$1: exit 2" $M render "$TMP/bad.scene" -o "$TMP/out.png"
    stderr_has "$1: message names it" "$2"
    one_line "$1: one line"
    [ ! -e "$TMP/out.png" ] && ok "$1: no output file" || bad "$1: no output file"
}
mk "$base" "bogus = 3"
bad_case "unknown key" "bad.scene:7: [panel.p] bogus: unknown key"
mk "$base" "[nonsense]"
bad_case "unknown section" "bad.scene:7: unknown section [nonsense]"
mk "[system]" "name = pendulum" "l = 2*(" "[time]" "t1 = 1" "[panel.p]" "kind = plot"
bad_case "bad expression" "bad.scene:3: [system] l: bad expression '2*('"
mk "[system]" "name = pendulum" "l = -1" "[time]" "t1 = 1" "[panel.p]" "kind = plot"
bad_case "out-of-range parameter" "bad.scene:3: [system] l: l = -1 is out of range"
mk "[system]" "name = pendulum" "g = 9.8 * q" "[time]" "t1 = 1" "[panel.p]" "kind = plot"
bad_case "unknown name" "bad.scene:3: [system] g: unknown name 'q'"
mk "[system]" "name = nosuch" "[time]" "t1 = 1" "[panel.p]" "kind = plot"
bad_case "unknown system" "bad.scene:2: [system] name: unknown system 'nosuch'"
mk "[system]" "name = pendulum" "[params]" "a = b" "b = a" "[time]" "t1 = a" "[panel.p]" "kind = plot"
bad_case "circular definition" "circular definition"
mk "$base" "x = theta + nothere"
bad_case "unknown variable in a plot" "bad.scene:7: [panel.p] x: unknown name 'nothere'"
mk "this is not a scene"
bad_case "not INI" "bad.scene:1: a key outside any [section]"
printf '[system]\nname = kepler\n[initial]\nx = 0\ny = 0\nvx = 0\nvy = 0\n[time]\nt1 = 1\n[panel.w]\nkind = world\n' > "$TMP/bad.scene"
bad_case "simulation that blows up" "bad.scene: kepler: derivative of vx is -nan at t = 0"
rm -f "$TMP/out.png"
expect_exit 2 "missing scene file: exit 2" $M render "$TMP/nothere.scene" -o "$TMP/out.png"
stderr_has "missing scene file named" "nothere.scene: No such file or directory"

# --set
expect_exit 2 "bad --set syntax: exit 2" $M render scenes/pendulum_phase.scene --set nodot -o "$TMP/out.png"
stderr_has "bad --set syntax named" "--set nodot: expected SECTION.KEY=VALUE"
expect_exit 2 "--set of an unknown key: exit 2" $M render scenes/pendulum_phase.scene --set system.q=1 -o "$TMP/out.png"
stderr_has "--set unknown key named" "--set system.q: unknown key: system 'pendulum' has no parameter 'q'"
one_line "--set unknown key: one line"
expect_exit 2 "--set of a bad value: exit 2" $M render scenes/pendulum_phase.scene --set system.l=-3 -o "$TMP/out.png"
stderr_has "--set bad value named" "--set system.l: l = -3 is out of range"
[ ! -e "$TMP/out.png" ] && ok "--set errors leave no output" || bad "--set errors leave no output"

# options and outputs
expect_exit 2 "unknown option: exit 2" $M render scenes/pendulum_phase.scene --bogus
expect_exit 2 "bad --size: exit 2" $M render scenes/pendulum_phase.scene --size 12 -o "$TMP/out.png"
expect_exit 2 "unknown output kind: exit 2" $M render scenes/pendulum_phase.scene -o "$TMP/out.xyz"
stderr_has "unknown output kind named" "cannot tell the output kind of"
expect_exit 2 "unwritable output: exit 2" $M render scenes/pendulum_phase.scene --size 320x180 -o "$TMP/no/such/dir/out.png"
stderr_has "unwritable output named" "$TMP/no/such/dir/out.png"
one_line "unwritable output: one line"
[ -z "$(ls "$TMP" | grep -v -e stdout -e stderr -e '\.csv$' -e bad.scene)" ] && ok "no temporary files left" || bad "no temporary files left" "$(ls "$TMP")"
expect_exit 2 "--at outside the span: exit 2" $M render scenes/pendulum_phase.scene --at 99 -o "$TMP/out.png"
expect_exit 2 "--frames outside the animation: exit 2" $M render scenes/kepler_orbit.scene --frames 0:99999 -o "$TMP/out.mp4"
[ ! -e "$TMP/out.mp4" ] && ok "failed video leaves no file" || bad "failed video leaves no file"

# a still with metadata, --scale, --at
expect_exit 0 "render a still" $M render scenes/pendulum_phase.scene --size 320x180 --set system.l=2 -o "$TMP/s.png" --quiet
python3 - "$TMP/s.png" <<'PY' && ok "PNG carries the scene name and parameters" || bad "PNG carries the scene name and parameters"
import sys, zlib
d = open(sys.argv[1], 'rb').read()
assert d[:8] == b'\x89PNG\r\n\x1a\n'
i, text = 8, b''
while i < len(d):
    n = int.from_bytes(d[i:i+4], 'big'); kind = d[i+4:i+8]
    if kind in (b'tEXt', b'iTXt'): text += d[i+8:i+8+n] + b'\n'
    if kind == b'tIME': sys.exit(1)
    i += 12 + n
assert b'mechanim:scene\x00pendulum_phase' in text, text
assert b'l=2' in text and b'--set system.l=2' in text, text
PY
expect_exit 0 "render --scale 2" $M render scenes/pendulum_phase.scene --size 320x180 --scale 2 -o "$TMP/s2.png"
$M hash "$TMP/s2.png" | grep -q ' 640x360 ' && ok "--scale 2 doubles the size" || bad "--scale 2 doubles the size"
expect_exit 0 "render --at" $M render scenes/incline_projectile.scene --size 320x180 --at 0.5 -o "$TMP/a.png"
expect_exit 0 "render twice" $M render scenes/incline_projectile.scene --size 320x180 --at 0.5 -o "$TMP/b.png"
[ "$($M hash "$TMP/a.png" | cut -d' ' -f1)" = "$($M hash "$TMP/b.png" | cut -d' ' -f1)" ] && ok "the same render gives the same pixels" || bad "the same render gives the same pixels"
expect_exit 0 "render a frame sequence" $M render scenes/kepler_orbit.scene --size 160x90 --frames 10:14 -o "$TMP/seq/"
[ "$(ls "$TMP/seq" | wc -l)" -eq 4 ] && ok "--frames 10:14 writes 4 frames" || bad "--frames 10:14 writes 4 frames" "$(ls "$TMP/seq")"

# eom: equations of motion from a [lagrangian] section
printf '[params]\nm = 1\nk = 4\n[lagrangian]\ncoords = x\nT = m*x'"'"'^2/2\nV = k*x^2/2\n' > "$TMP/spring.scene"
expect_exit 0 "eom prints the derived equations" $M eom "$TMP/spring.scene"
grep -qF "x:  m*x'' + k*x = 0" "$TMP/stdout" && ok "eom: the mass-spring equation m*x'' + k*x = 0" || bad "eom: the mass-spring equation" "$(cat "$TMP/stdout")"
grep -qF "p_x = m*x'" "$TMP/stdout" && ok "eom: the momentum p_x = m*x'" || bad "eom: the momentum"
grep -q "conserved" "$TMP/stdout" && ok "eom: h reported as conserved" || bad "eom: h reported as conserved"
expect_exit 0 "eom --latex" $M eom "$TMP/spring.scene" --latex
grep -qF 'm \ddot{x} + k x &= 0' "$TMP/stdout" && ok "eom --latex puts dots over the coordinates" || bad "eom --latex" "$(cat "$TMP/stdout")"
printf '[params]\nm = 1\n[lagrangian]\ncoords = x\nT = m*x'"'"'^2/2 + q\n' > "$TMP/bad.scene"
expect_exit 2 "eom with an unknown name: exit 2" $M eom "$TMP/bad.scene"
stderr_has "eom names the expression and the name" "[lagrangian] T = m*x'^2/2 + q: unknown name 'q'"

# a state given in part is completed by the system: a block launched down the slope without a
# regime flag slides down (mode -1), not up
printf '[system]\nname = incline_block\ntheta = 30*deg\nmu_k = 0.1\nmu_s = 0.2\n[initial]\nx = 0\nv = -2\nd = 0\n[time]\nt1 = 0.5\n[panel.p]\nkind = plot\nx = t\ny = x\n' > "$TMP/down.scene"
expect_exit 0 "sim of a block launched down the slope" $M sim "$TMP/down.scene" --dt 0.25
m=$(sed -n 2p "$TMP/stdout" | cut -d, -f5)
[ "$m" = "-1" ] && ok "the regime follows the launch direction (mode -1)" || bad "the regime follows the launch direction" "mode $m: $(sed -n 1,2p "$TMP/stdout")"
v=$(sed -n 4p "$TMP/stdout" | cut -d, -f3)
python3 -c "import sys; v=float(sys.argv[1]); sys.exit(0 if abs(v - (-2 - 9.8*(0.5 - 0.1*0.8660254037844386)*0.5)) < 1e-9 else 1)" "$v" && ok "it accelerates down at g (sin - mu_k cos)" || bad "it accelerates down at g (sin - mu_k cos)" "v(0.5) = $v"

# labels with the run's variables are filled in per frame
printf '[system]\nname = pendulum\n[initial]\ntheta = 1\nomega = 0\n[time]\nt1 = 2\n[panel.p]\nkind = plot\nx = t\ny = theta\n[label.clock]\npanel = p\ntext = t = {t:.2f} s\n' > "$TMP/clock.scene"
expect_exit 0 "a label with {t} renders at t = 0.5" $M render "$TMP/clock.scene" --size 320x180 --at 0.5 -o "$TMP/c1.png"
expect_exit 0 "a label with {t} renders at t = 0.5 again" $M render "$TMP/clock.scene" --size 320x180 --at 0.5 -o "$TMP/c2.png"
printf '[system]\nname = pendulum\n[initial]\ntheta = 1\nomega = 0\n[time]\nt1 = 2\n[panel.p]\nkind = plot\nx = t\ny = theta\n[label.clock]\npanel = p\ntext = t = 0.50 s\n' > "$TMP/fixed.scene"
expect_exit 0 "the same label written out renders" $M render "$TMP/fixed.scene" --size 320x180 --at 0.5 -o "$TMP/c3.png"
h1=$($M hash "$TMP/c1.png" | cut -d' ' -f1); h3=$($M hash "$TMP/c3.png" | cut -d' ' -f1)
[ "$h1" = "$h3" ] && ok "{t:.2f} at t = 0.5 draws exactly 't = 0.50 s'" || bad "{t:.2f} at t = 0.5 draws exactly 't = 0.50 s'"
printf '[system]\nname = pendulum\n[time]\nt1 = 2\n[panel.p]\nkind = plot\nx = t\ny = theta\n[label.bad]\npanel = p\ntext = {nothere}\n' > "$TMP/bad.scene"
expect_exit 2 "a label field with an unknown name: exit 2" $M render "$TMP/bad.scene" -o "$TMP/out.png"
stderr_has "the label field's name is named" "unknown name 'nothere'"
