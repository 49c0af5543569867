#!/usr/bin/env bash
# The editor's Reference view (docs/EDITOR.md) as a user runs it, under Xvfb: B = the path-traced
# reference of the default head, traced in the background at a quarter of the viewport's pixels;
# the split shows raster | reference, exposure does not restart the trace, a light change does
# (its samples drop, then rise again), an orbit drag restarts it once, and it can be turned off. The pictures are then
# checked with oiiotool/idiff. A few seconds of tracing in all.
set -u
ET=$(realpath "$1"); SRC=$(realpath "$2")
if [[ -z "${EYETOOTH_XVFB_RESULT:-}" ]]; then  # one X server: re-run under xvfb-run (as test_editor_session.sh)
  if ! command -v xvfb-run >/dev/null; then echo "xvfb-run not installed: skipping"; exit 77; fi
  result=$(mktemp)
  EYETOOTH_XVFB_RESULT="$result" xvfb-run -a -s "-screen 0 1280x800x24" bash "$0" "$@"
  rc=$?
  code=$(cat "$result" 2>/dev/null); rm -f "$result"
  exit "${code:-$rc}"
fi
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
mkdir -p "$T/work" "$T/config"
cd "$T/work"
export XDG_CONFIG_HOME="$T/config"
# A cache of the test's own (generated textures, environments, the editor's program record):
# nothing the user's sessions left there changes what the test sees, and the test leaves nothing
# in theirs. Its first session fills it.
export EYETOOTH_CACHE_DIR="$T/cache"
fails=0; passes=0
ok()  { passes=$((passes+1)); }
bad() { echo "FAIL: $*"; fails=$((fails+1)); }
finish() { echo "editor reference: $passes passed, $fails failed"; [[ $fails -eq 0 ]]; echo $? > "$EYETOOTH_XVFB_RESULT"; }

# No first-start shader warm-up beside the path tracer (its own cache has no stamp; the session
# test covers the warm-up).
edit() { timeout 300 "$ET" edit --size 960x600 --no-shader-warmup "$@"; }
png_size() { python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); print('%d %d' % struct.unpack('>II', d[16:24]))" "$1"; }
# "Avg" or "StdDev" of channel R of a PNG, or of a region of it (WxH+X+Y), in 0..1.
stat_of() {
  local geom=${3:-}
  [[ -n "$geom" ]] || { read -r w h <<<"$(png_size "$1")"; geom="${w}x${h}+0+0"; }
  oiiotool "$1" --cut "$geom" --printstats | sed -n "s/^ *Stats $2: //p" | awk '{print $1}'
}
mean_error() { idiff "$1" "$2" 2>/dev/null | sed -n 's/^ *Mean error = //p'; }

# The default head with post.exposure pinned to 0 (the test does not depend on presets/default.json).
START="$T/start.json"
"$ET" preset show "$SRC/presets/default.json" > "$T/resolved.json"
python3 - "$T/resolved.json" "$START" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d.setdefault("post", {})["exposure"] = 0.0
json.dump(d, open(sys.argv[2], "w"), indent=2)
PY
KEY=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1])).get('light0', {}).get('intensity', 1.0))" "$START")
LIT=$(python3 -c "print(float('$KEY') * 2.5)")

cat > "$T/reference.txt" <<SCRIPT
wait 2
screenshot $T/raster.png
reference-scale 0.25
reference-spp 16
reference on
wait-reference 4
expect-reference-runs 1
view split
split 0.5
screenshot $T/split.png
split 0
screenshot $T/reference.png
view diff
screenshot $T/diff.png
view split
# Exposure is applied to the traced image on display: the trace goes on.
set post.exposure 1
wait 3
expect-reference-runs 1
screenshot $T/reference_bright.png
undo
# A light change restarts it: the current look's samples drop to 0 at once, then rise again.
set light0.intensity $LIT
expect-reference-below 1
wait-reference 4
expect-reference-runs 2
screenshot $T/reference_lit.png
# An orbit drag changes the camera on every frame of the drag: one restart, after it.
drag viewport 80 -20
wait-reference 1
expect-reference-runs 3
reference off
view a
quit
SCRIPT
t0=$(date +%s.%N)
out=$(edit "$START" --no-config --script "$T/reference.txt" 2>&1); rc=$?
secs=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
echo "reference session: ${secs} s"; grep '^reference:' <<<"$out"
[[ $rc -eq 0 ]] && ok || bad "reference session exited $rc: $out"

if [[ $rc -eq 0 ]]; then
  read -r w h <<<"$(png_size "$T/split.png")"
  half=$((w / 2 - 4))
  # The split's right half is the reference: a lit face, not black or flat.
  avg=$(stat_of "$T/split.png" Avg "${half}x${h}+$((w - half))+0")
  sd=$(stat_of "$T/split.png" StdDev "${half}x${h}+$((w - half))+0")
  awk -v a="$avg" -v s="$sd" 'BEGIN { exit !(a > 0.05 && s > 0.03) }' && ok \
    || bad "the reference half of the split is black or flat (avg $avg, stddev $sd; 0..1)"
  # Upright and framed as the raster: closer to the raster than to the raster upside down
  # (both images show the same face; the physical model differs, so only the order is stated).
  oiiotool "$T/raster.png" --flip -o "$T/raster_flipped.png"
  e=$(mean_error "$T/reference.png" "$T/raster.png"); ef=$(mean_error "$T/reference.png" "$T/raster_flipped.png")
  awk -v e="$e" -v f="$ef" 'BEGIN { exit !(e != "" && e < 0.8 * f) }' && ok \
    || bad "the reference is not aligned with the raster (mean error $e, upside down $ef)"
  # Exposure +1 on display brightens the reference without restarting it.
  a0=$(stat_of "$T/reference.png" Avg); a1=$(stat_of "$T/reference_bright.png" Avg)
  awk -v a="$a0" -v b="$a1" 'BEGIN { exit !(b > a * 1.15) }' && ok || bad "exposure +1 did not brighten the reference ($a0 -> $a1)"
  # The same seed draws the same samples, so the means differ by the change alone; the environment,
  # the dark background and filmic compress a 2.5x key light to about +7% of the mean.
  a2=$(stat_of "$T/reference_lit.png" Avg)
  awk -v a="$a0" -v b="$a2" 'BEGIN { exit !(b > a * 1.03) }' && ok || bad "the restarted reference does not show the brighter key light ($a0 -> $a2)"
  m=$(stat_of "$T/diff.png" Avg)
  awk -v m="$m" 'BEGIN { exit !(m > 0) }' && ok || bad "the difference view against the reference is empty"
fi
ls -A "$T/work" | grep -q . && bad "files written to the working directory: $(ls -A "$T/work")" || ok
if [[ -n "${EYETOOTH_TEST_KEEP:-}" ]]; then mkdir -p "$EYETOOTH_TEST_KEEP" && cp "$T"/*.png "$EYETOOTH_TEST_KEEP"/; fi
finish
