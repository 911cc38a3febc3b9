# tests/cli/test_animation.sh - encoded animations checked with ffprobe: codec, pixel format,
# colour tags, frame count and duration with the holds at both ends; even sizes enforced;
# frame sequences numbered with the holds; and the same frame rendered alone or within a run
# gives the same pixels.
. tests/cli/lib.sh

probe() { # FILE ENTRY: one value from ffprobe's stream/format entries
    ffprobe -v error -count_frames -show_entries "stream=$2" -of default=nw=1:nk=1 "$1" 2>/dev/null | head -1
}
expect_exit 0 "render an MP4" $M render scenes/kepler_orbit.scene --size 320x180 --fps 15 --duration 2 -o "$TMP/k.mp4" --quiet
check "mp4 codec is h264" [ "$(probe "$TMP/k.mp4" codec_name)" = h264 ]
check "mp4 pixel format is yuv420p" [ "$(probe "$TMP/k.mp4" pix_fmt)" = yuv420p ]
check "mp4 is tagged BT.709" [ "$(probe "$TMP/k.mp4" color_space)" = bt709 ]
check "mp4 has 2 s x 15 fps = 30 frames of motion and 15 held at each end" [ "$(probe "$TMP/k.mp4" nb_read_frames)" = 60 ]
d=$(ffprobe -v error -show_entries format=duration -of default=nw=1:nk=1 "$TMP/k.mp4")
check "mp4 lasts 1 + 2 + 1 s" [ "$d" = 4.000000 ]
check "mp4 is 320x180" [ "$(probe "$TMP/k.mp4" width)x$(probe "$TMP/k.mp4" height)" = 320x180 ]
head -c 64 "$TMP/k.mp4" | od -c | grep -q 'm   o   o   v' && ok "mp4 has faststart (moov first)" || bad "mp4 has faststart (moov first)"

expect_exit 0 "render an odd size" $M render scenes/foucault_pendulum.scene --size 321x181 --duration 0.5 --set time.hold=0 -o "$TMP/f.mp4"
check "odd sizes are rounded up to even" [ "$(probe "$TMP/f.mp4" width)x$(probe "$TMP/f.mp4" height)" = 322x182 ]
check "the scene's 30 fps: 0.5 s without holds is 15 frames" [ "$(probe "$TMP/f.mp4" nb_read_frames)" = 15 ]

expect_exit 0 "render a WebM" $M render scenes/pendulum_phase.scene --size 320x180 --duration 1 --fps 10 --set time.hold=0.5 -o "$TMP/p.webm"
check "webm codec is vp9" [ "$(probe "$TMP/p.webm" codec_name)" = vp9 ]
check "webm has 10 frames and holds of 0.5 s at both ends" [ "$(probe "$TMP/p.webm" nb_read_frames)" = 20 ]
expect_exit 0 "render a GIF" $M render scenes/incline_projectile.scene --size 320x180 --duration 1 --fps 10 "--set" "time.hold=0, 1" -o "$TMP/i.gif"
check "gif codec is gif" [ "$(probe "$TMP/i.gif" codec_name)" = gif ]
check "gif has 10 frames and a 1 s hold at the end only" [ "$(probe "$TMP/i.gif" nb_read_frames)" = 20 ]

# colour survives the encoder: the Sun of the last Kepler frame is orange, not blue
ffmpeg -v error -sseof -0.1 -i "$TMP/k.mp4" -frames:v 1 -y "$TMP/last.png" 2>/dev/null
expect_exit 0 "render the same frame as PNG" $M render scenes/kepler_orbit.scene --size 320x180 --fps 15 --duration 2 --frames 29:30 -o "$TMP/last_%05d.png"
# the last frame of the motion is video frame 15 + 29 = 44, held to 59
check "the last frame comes with its 15 held copies" [ "$(ls "$TMP"/last_*.png | wc -l)" -eq 16 ] && [ -f "$TMP/last_00044.png" ]
check "the held copies are the same picture" [ "$($M hash "$TMP/last_00044.png" | cut -d' ' -f1)" = "$($M hash "$TMP/last_00059.png" | cut -d' ' -f1)" ]
python3 - "$TMP/last.png" "$TMP/last_00044.png" <<'PY' && ok "the decoded last frame matches the rendered one (mean error < 3 levels)" || bad "the decoded last frame matches the rendered one"
import sys, zlib
def png(path):
    d = open(path, 'rb').read(); i = 8; idat = b''; w = h = 0
    while i < len(d):
        n = int.from_bytes(d[i:i+4], 'big'); k = d[i+4:i+8]; c = d[i+8:i+8+n]
        if k == b'IHDR': w, h, depth, ctype = int.from_bytes(c[:4], 'big'), int.from_bytes(c[4:8], 'big'), c[8], c[9]
        if k == b'IDAT': idat += c
        i += 12 + n
    bpp = {2: 3, 6: 4}[ctype]; raw = zlib.decompress(idat); rows = []; prev = bytearray(w * bpp); o = 0
    for y in range(h):
        f = raw[o]; row = bytearray(raw[o+1:o+1+w*bpp]); o += 1 + w * bpp
        for x in range(len(row)):
            a = row[x-bpp] if x >= bpp else 0; b = prev[x]; c = prev[x-bpp] if x >= bpp else 0
            if f == 1: row[x] = (row[x] + a) & 255
            elif f == 2: row[x] = (row[x] + b) & 255
            elif f == 3: row[x] = (row[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p-a), abs(p-b), abs(p-c)
                row[x] = (row[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(row[x*bpp:x*bpp+3]) for x in range(w)]); prev = row
    return rows
a, b = png(sys.argv[1]), png(sys.argv[2])
err = sum(abs(p - q) for ra, rb in zip(a, b) for pa, pb in zip(ra, rb) for p, q in zip(pa, pb)) / (3 * len(a) * len(a[0]))
sys.exit(0 if err < 3 else 1)
PY

# the same frame, alone or within a run
expect_exit 0 "render a frame sequence" $M render scenes/incline_projectile.scene --size 256x144 --duration 1 --fps 8 -o "$TMP/seq/"
check "a directory gets one PNG per frame, the holds' 8 + 8 included" [ "$(ls "$TMP/seq" | wc -l)" -eq 24 ]
expect_exit 0 "render frames 5:6 alone" $M render scenes/incline_projectile.scene --size 256x144 --duration 1 --fps 8 --frames 5:6 -o "$TMP/one/"
b=$(ls "$TMP/one")
check "frame 5 alone is one file, numbered as in the whole video (8 + 5)" [ "$b" = frame_00013.png ]
check "frame 5 alone is frame 5 of the run" [ "$($M hash "$TMP/seq/$b" | cut -d' ' -f1)" = "$($M hash "$TMP/one/$b" | cut -d' ' -f1)" ]
expect_exit 0 "render frames 0:1 alone" $M render scenes/incline_projectile.scene --size 256x144 --duration 1 --fps 8 --frames 0:1 -o "$TMP/start/"
check "frames 0:1 bring the start hold: 1 + 8 files" [ "$(ls "$TMP/start" | wc -l)" -eq 9 ]
check "the start hold shows frame 0" [ "$($M hash "$TMP/start/frame_00008.png" | cut -d' ' -f1)" = "$($M hash "$TMP/seq/frame_00000.png" | cut -d' ' -f1)" ]

# the progress bar (drawn by the CLI from the pipeline's progress callback) shows on a terminal
# only: script(1) gives the render a pseudo-terminal; the bar always shows its last frame
script -qec "$M render scenes/pendulum_phase.scene --size 160x90 --duration 0.2 --fps 10 -o $TMP/bar.gif" /dev/null > "$TMP/tty.txt" 2>&1
grep -q 'frame 22/22' "$TMP/tty.txt" && ok "progress bar on a terminal ends at frame 22/22 (2 + two 1 s holds)" || bad "progress bar on a terminal ends at frame 22/22" "$(head -c 300 "$TMP/tty.txt")"
script -qec "$M render scenes/pendulum_phase.scene --size 160x90 --duration 0.2 --fps 10 -o $TMP/bar2.gif --quiet" /dev/null > "$TMP/tty.txt" 2>&1
grep -q 'frame' "$TMP/tty.txt" && bad "--quiet: no progress bar on a terminal" || ok "--quiet: no progress bar on a terminal"
$M render scenes/pendulum_phase.scene --size 160x90 --duration 0.2 --fps 10 -o "$TMP/bar3.gif" 2> "$TMP/stderr"
# (a layout warning may be there: at 160x90 the legend has no room; the bar may not)
if grep -q 'frame' "$TMP/stderr" || grep -q "$(printf '\r')" "$TMP/stderr"; then
    bad "no progress bar when stderr is not a terminal" "$(head -c 300 "$TMP/stderr")"
else
    ok "no progress bar when stderr is not a terminal"
fi
