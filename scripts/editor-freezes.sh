#!/usr/bin/env bash
# The editor's longest frames per action (issue 14: the window never freezes longer than 100 ms).
# Opens `eyetooth edit` under Xvfb at 1600x900 (a viewport of about 1280x720), runs the actions
# below, each under a `mark`, and prints the frame log's summary (app/editor/frame_log.h).
#   scripts/editor-freezes.sh [--cold] [--no-shader-warmup] [--out FILE.json]
# --cold: empty eyetooth and Mesa caches (first-run numbers: shader compiles, prefilters,
# texture generation); default: the caches of a second run (the numbers a working artist sees).
# --no-shader-warmup: the editor's option (a first start then compiles on its UI thread).
# A measurement, not a test: it never fails on a time. Needs Xvfb (apt install xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
EYETOOTH=${EYETOOTH:-./build/app/eyetooth}
cold=0
edit_args=()
out=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --cold) cold=1 ;;
    --no-shader-warmup) edit_args+=(--no-shader-warmup) ;;
    --out) out="$2"; shift ;;
    -h|--help) sed -n 2,9p "$0"; exit 0 ;;
    *) echo "editor-freezes: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
command -v Xvfb >/dev/null || { echo "editor-freezes: needs Xvfb (apt install xvfb)" >&2; exit 2; }
work=$(mktemp -d)
trap 'kill "${xvfb_pid:-}" 2>/dev/null || true; rm -rf "$work"' EXIT
if [[ $cold == 1 ]]; then
  export EYETOOTH_CACHE_DIR="$work/cache" MESA_SHADER_CACHE_DIR="$work/mesa"
fi
hdri=$(pwd)/../shared/hdri/courtyard.exr
[[ -f $hdri ]] || hdri=""
cat > "$work/actions.txt" <<SCRIPT
mark startup
wait-scene
wait 40
mark idle
wait 20
mark slider-drag
drag post.exposure 150 0
wait 20
mark camera-orbit
drag viewport 200 60
wait 20
mark iris-colour
set iris.color blue
wait 60
mark iris-seed
set iris.seed 7
wait 60
mark shadowed-light-on
set light2.enabled true
wait 40
mark environment-sky
set env.builtin sky
wait 60
${hdri:+mark environment-file
set env.path $hdri
wait 60}
mark environment-studio
reset env.path
reset env.builtin
wait 60
mark scene-eyes-teeth
set scene.model eyes_teeth
wait 40
mark scene-head
set scene.model head
wait 40
mark bake
set bake.size 64
set bake.samples 2
bake skin
wait-bake
wait 20
mark ab-open
snapshot-b
view split
wait 60
mark ab-edit
set post.exposure 0.5
wait 40
view a
mark quit
quit
SCRIPT
display=":$((90 + RANDOM % 100))"
Xvfb "$display" -screen 0 1600x900x24 >/dev/null 2>&1 &
xvfb_pid=$!
sleep 1
DISPLAY=$display "$EYETOOTH" edit --no-config -s 1600x900 --script "$work/actions.txt" --frame-log "$work/frames.json" "${edit_args[@]}"
[[ -n $out ]] && cp "$work/frames.json" "$out"
if command -v python3 >/dev/null; then
  python3 - "$work/frames.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{'mark':<22}{'frames':>7}{'mean':>8}{'p95':>8}{'max':>8}  over {j['freeze_ms']:.0f} ms   moving: frames mean p95")
for m in j["marks"]:
    moving = f"{m['moving_frames']:>7}{m['moving_mean_ms']:>7.1f}{m['moving_p95_ms']:>7.1f}" if "moving_frames" in m else ""
    print(f"{m['mark']:<22}{m['frames']:>7}{m['mean_ms']:>8.1f}{m['p95_ms']:>8.1f}{m['max_ms']:>8.1f}  {m['over_freeze']:<12}{moving}")
PY
else
  cat "$work/frames.json"
fi
