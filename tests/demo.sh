#!/bin/sh
# tests/demo.sh - `make demo`: render the scene gallery into out/: every scene as a still PNG
# and as an H.264 MP4 (one of the two is each scene's default output).
cd "$(dirname "$0")/.." || exit 2
mkdir -p out
for s in scenes/*.scene; do
    name=$(basename "$s" .scene)
    ./mechanim render "$s" -o "out/$name.png" --quiet || exit 2
    ./mechanim render "$s" -o "out/$name.mp4" --quiet || exit 2
    echo "out/$name.png  out/$name.mp4"
done
