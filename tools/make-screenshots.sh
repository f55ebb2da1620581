#!/usr/bin/env bash
# Renders the README's pictures with the editor's own scripted mode (marionette --screenshot),
# from the built-in sample humanoid, into docs/images/. Needs a release build
# (tools/dev.sh run or test first); uses Xvfb when there is no display.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin="$here/build/release/editor/marionette"
out="$here/docs/images"
[ -x "$bin" ] || { echo "make-screenshots: build first (tools/dev.sh run)" >&2; exit 1; }
mkdir -p "$out"
export QT3D_RENDERER=opengl
run() {
  if [ -z "${DISPLAY:-}" ]; then
    xvfb-run -a -s "-screen 0 1600x1000x24" "$bin" "$@"
  else
    "$bin" "$@"
  fi
}
run --screenshot "$out/editor-window.png" --window --size 1400x880
run --screenshot "$out/quad-xray.png" --view quad --shading xray --size 1200x760
run --screenshot "$out/perspective-wireframe.png" --view perspective --shading solid-wireframe --size 600x760
run --screenshot "$out/weights-heatmap.png" --view front --size 700x900 --weights l_hip
pose=$(mktemp --suffix=.json)
trap 'rm -f "$pose"' EXIT
echo '{"angles_deg":{"l_shoulder":[0,0,50],"l_elbow":[-60,0,0],"r_hip":[-35,0,0],"r_knee":[50,0,0]}}' >"$pose"
run --screenshot "$out/pose-limits.png" --view quad --size 1200x900 --pose "$pose" --limits l_elbow
echo "make-screenshots: wrote $(ls "$out" | tr '\n' ' ')"
