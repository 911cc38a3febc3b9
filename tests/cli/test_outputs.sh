# tests/cli/test_outputs.sh - where outputs go: a symlink is written through, a device node or
# FIFO in place, "-" is standard output, a write error on standard output is an error, and a
# signal or a failure leaves no temporary file and no partial frame sequence. Device nodes are
# made with mknod inside this run's temporary directory (never a real /dev path); the tests
# that need mknod say so and are skipped when it is refused (not root, a nodev file system).
. tests/cli/lib.sh

K=scenes/kepler_orbit.scene
# without holds, so that --frames 0:N writes N frames (the holds are test_animation.sh's)
SMALL="--size 160x90 --quiet --set time.hold=0"

# none_left NAME DIR: no temporary file or hidden frame directory anywhere under DIR
none_left() {
    left=$(find "$2" -name '*.tmp-*' -o -name '.mechanim-*' | head -n 3)
    if [ -z "$left" ]; then ok "$1"; else bad "$1" "left: $left"; fi
}

# ---- device nodes: written in place, never replaced ----
if mknod "$TMP/null" c 1 3 2>/dev/null && mknod "$TMP/full" c 1 7 2>/dev/null; then
    expect_exit 0 "sim -o a null device: exit 0" $M sim $K -o "$TMP/null"
    check "sim -o a null device leaves it a device" test -c "$TMP/null"
    expect_exit 0 "render a still to a null device" $M render $K -o "$TMP/null" --format png $SMALL
    check "render leaves the null device a device" test -c "$TMP/null"
    expect_exit 0 "render an mp4 to a null device" $M render $K -o "$TMP/null" --format mp4 $SMALL --frames 0:10
    check "mp4 to a device leaves it a device" test -c "$TMP/null"
    expect_exit 2 "sim into a full device: exit 2" $M sim $K -o "$TMP/full"
    stderr_has "a full device is named with its cause" "No space left on device"
    one_line "a full device: one line"
    check "the full device stays a device" test -c "$TMP/full"
    # a write error on standard output is reported, whatever the command
    for c in "list" "list kepler" "eom scenes/lagrange_wedge.scene" "hash scenes/gallery/kepler_orbit.png" "sim $K" "--help" "render --help"; do
        $M $c > "$TMP/full" 2> "$TMP/stderr"
        rc=$?
        [ "$rc" -eq 2 ] && ok "$c into a full disk: exit 2" || bad "$c into a full disk: exit 2" "exit $rc"
        stderr_has "$c into a full disk: says so" "cannot write standard output: No space left on device"
    done
    none_left "device tests leave no temporary file" "$TMP"
else
    echo "note: mknod refused here: device-node tests skipped"
fi

# ---- FIFOs: written in place, streamable formats ----
mkfifo "$TMP/fifo"
cat "$TMP/fifo" > "$TMP/from_fifo.csv" &
expect_exit 0 "sim -o a FIFO: exit 0" $M sim $K -o "$TMP/fifo" --dt 0.5
wait
head -1 "$TMP/from_fifo.csv" | grep -q '^t,x,y' && ok "the FIFO's reader got the CSV" || bad "the FIFO's reader got the CSV"
check "the FIFO stays a FIFO" test -p "$TMP/fifo"
cat "$TMP/fifo" > "$TMP/from_fifo.mp4" &
expect_exit 0 "an mp4 into a FIFO: exit 0" $M render $K -o "$TMP/fifo" --format mp4 $SMALL --frames 0:20
wait
n=$(ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$TMP/from_fifo.mp4" 2>/dev/null)
[ "$n" = 20 ] && ok "the FIFO's mp4 (fragmented) decodes to 20 frames" || bad "the FIFO's mp4 decodes to 20 frames" "$n"

# ---- standard output ----
expect_exit 0 "sim -o - writes standard output" $M sim $K -o - --dt 0.5
head -1 "$TMP/stdout" | grep -q '^t,x,y' && ok "sim -o - is the CSV" || bad "sim -o - is the CSV"
check "sim -o - makes no file named -" test ! -e ./-
expect_exit 2 "sim -o - --events -: exit 2" $M sim $K -o - --events -
stderr_has "both tables to stdout are refused" "cannot go to standard output"
expect_exit 0 "render -o - --format png" $M render $K -o - --format png $SMALL
head -c 8 "$TMP/stdout" | od -An -c | grep -q 'P   N   G' && ok "render -o - --format png is a PNG" || bad "render -o - --format png is a PNG"
# without --format, "-" takes the scene's kind (mp4 for the Kepler scene): fragmented MP4
$M render $K -o - $SMALL --frames 0:15 > "$TMP/out.mp4" 2> "$TMP/stderr"
n=$(ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$TMP/out.mp4" 2>/dev/null)
[ "$n" = 15 ] && ok "render -o - streams the scene's mp4 (15 frames)" || bad "render -o - streams the scene's mp4" "$n: $(head -c 200 "$TMP/stderr")"
$M render $K -o - --format frames $SMALL --frames 0:4 > "$TMP/stream.png" 2> "$TMP/stderr"
n=$(ffprobe -v error -f image2pipe -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$TMP/stream.png" 2>/dev/null)
[ "$n" = 4 ] && ok "frames to - are 4 PNGs one after another" || bad "frames to - are 4 PNGs" "$n"
expect_exit 2 "an unknown --format: exit 2" $M render $K -o - --format avi
stderr_has "an unknown --format names the kinds" "png, frames, mp4, webm, gif"
check "render -o - makes no file named -" test ! -e ./-

# ---- symlinks: written through ----
echo old > "$TMP/target.csv"
chmod 640 "$TMP/target.csv"
ln -s target.csv "$TMP/link.csv"
expect_exit 0 "sim -o a symlink: exit 0" $M sim $K -o "$TMP/link.csv" --dt 0.5
check "the symlink stays a symlink" test -L "$TMP/link.csv"
head -1 "$TMP/target.csv" | grep -q '^t,x,y' && ok "its target holds the CSV" || bad "its target holds the CSV"
mode=$(stat -c %a "$TMP/target.csv")
[ "$mode" = 640 ] && ok "the replaced file keeps its permission bits" || bad "the replaced file keeps its permission bits" "$mode"
mkdir "$TMP/sub"
ln -s sub/made.png "$TMP/dangling.png"
expect_exit 0 "a dangling symlink: exit 0" $M render $K -o "$TMP/dangling.png" $SMALL
check "a dangling symlink's target is created" test -f "$TMP/sub/made.png"
check "the dangling symlink stays a symlink" test -L "$TMP/dangling.png"
ln -s loop1 "$TMP/loop2"
ln -s loop2 "$TMP/loop1"
expect_exit 2 "a symlink loop: exit 2" $M sim $K -o "$TMP/loop1"
stderr_has "a symlink loop is named" "Too many levels of symbolic links"

# ---- a directory where a file is wanted ----
mkdir "$TMP/d.png"
expect_exit 2 "-o d.png where d.png is a directory: exit 2" $M render $K -o "$TMP/d.png" $SMALL
stderr_has "-o d.png names the directory" "d.png': it is a directory"
check "nothing was written into d.png/" test -z "$(ls -A "$TMP/d.png")"

# ---- frame sequences: all frames or none ----
mkdir "$TMP/seq"
echo keep > "$TMP/seq/notes.txt"
expect_exit 0 "frames into a directory holding other files" $M render $K -o "$TMP/seq/" $SMALL --frames 0:6
n=$(ls "$TMP/seq" | grep -c '^frame_')
[ "$n" = 6 ] && ok "the directory holds the 6 frames" || bad "the directory holds the 6 frames" "$n"
check "the other file is kept" grep -q keep "$TMP/seq/notes.txt"
none_left "frames leave no hidden directory" "$TMP/seq"
# a render that fails half way (an unwritable frame name) leaves no frame
mkdir "$TMP/seq2"
mkdir "$TMP/seq2/frame_00003.png"
expect_exit 2 "frames onto a directory in the way: exit 2" $M render $K -o "$TMP/seq2/" $SMALL --frames 0:6
n=$(ls "$TMP/seq2" | grep -c '^frame_')
[ "$n" = 1 ] && ok "a failed sequence leaves none of its frames" || bad "a failed sequence leaves none of its frames" "$n"
none_left "a failed sequence leaves no hidden directory" "$TMP/seq2"

# ---- signals: every temporary output removed, exit 128 + signal ----
# wait_for PATTERN: poll (up to 20 s) until a file matching the glob exists
wait_for() {
    i=0
    while [ $i -lt 200 ]; do
        for f in $1; do [ -e "$f" ] && return 0; done
        sleep 0.1
        i=$((i + 1))
    done
    return 1
}
$M render $K -o "$TMP/sig/" --size 1280x720 --quiet 2> "$TMP/stderr" &
pid=$!
if wait_for "$TMP/sig/.mechanim-*/frame_00002.png"; then
    kill -TERM $pid
    wait $pid
    rc=$?
    [ "$rc" -eq 143 ] && ok "SIGTERM during a frame sequence: exit 143" || bad "SIGTERM during a frame sequence: exit 143" "exit $rc"
    check "SIGTERM leaves no frame and removes the directory it made" test ! -e "$TMP/sig"
else
    kill $pid 2>/dev/null
    wait $pid
    bad "the frame sequence started" "$(head -c 200 "$TMP/stderr")"
fi
$M render $K -o "$TMP/sig.mp4" --size 1280x720 --quiet 2> "$TMP/stderr" &
pid=$!
if wait_for "$TMP/sig.mp4.tmp-*"; then
    sleep 0.3
    kill -HUP $pid
    wait $pid
    rc=$?
    [ "$rc" -eq 129 ] && ok "SIGHUP during an mp4: exit 129" || bad "SIGHUP during an mp4: exit 129" "exit $rc"
    none_left "SIGHUP leaves no temporary file" "$TMP"
    check "SIGHUP leaves no mp4" test ! -e "$TMP/sig.mp4"
else
    kill $pid 2>/dev/null
    wait $pid
    bad "the mp4 render started" "$(head -c 200 "$TMP/stderr")"
fi
# SIGINT: a background job of this shell ignores it, so python starts mechanim with the
# default action restored, as an interactive shell would
python3 - "$M" "$K" "$TMP" <<'EOF' > "$TMP/py.out" 2>&1
import glob, os, signal, subprocess, sys, time
m, scene, tmp = sys.argv[1:4]
p = subprocess.Popen([m, "render", scene, "--size", "1280x720", "--quiet", "-o", tmp + "/int.webm"],
                     preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
                     stderr=subprocess.DEVNULL)
for _ in range(400):
    if glob.glob(tmp + "/int.webm.tmp-*"):
        break
    time.sleep(0.05)
p.send_signal(signal.SIGINT)
print("rc", p.wait())
EOF
grep -q '^rc 130$' "$TMP/py.out" && ok "SIGINT during a render: exit 130" || bad "SIGINT during a render: exit 130" "$(cat "$TMP/py.out")"
none_left "SIGINT leaves no temporary file" "$TMP"
check "SIGINT leaves no webm" test ! -e "$TMP/int.webm"
