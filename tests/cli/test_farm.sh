#!/usr/bin/env bash
# Render-farm turntables (docs/TURNTABLE.md "Render farms"): one sequence split over tasks that
# run at the same time, then `turntable --merge`. The union must be bit-identical to one run,
# and the merge must refuse what a farm gets wrong (a task not run, other settings, a broken
# frame, an interrupted task).
set -u
ET="$1"; SRC="$2"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
source "$(dirname "$0")/lib.sh"
LOOK=(--preset "$SRC/presets/reference-sphere.json" --size 64x48 --frames 6 --quiet)
PY=python3

# 1. One run, and the same sequence as three tasks running in parallel (two by --task, one by --range).
"$ET" turntable "${LOOK[@]}" --out "$T/one/f_####.exr" --out "$T/one/f_####.png" || bad "one run"
"$ET" turntable "${LOOK[@]}" --task 1 --frames-per-task 2 --out "$T/farm/f_####.exr" --out "$T/farm/f_####.png" & p1=$!
"$ET" turntable "${LOOK[@]}" --task 2 --frames-per-task 2 --out "$T/farm/f_####.exr" --out "$T/farm/f_####.png" & p2=$!
"$ET" turntable "${LOOK[@]}" --range 5-6 --out "$T/farm/f_####.exr" --out "$T/farm/f_####.png" & p3=$!
for p in $p1 $p2 $p3; do wait $p || bad "a task failed"; done
[[ -f $T/farm/f.manifest.0001-0002.json && -f $T/farm/f.manifest.0003-0004.json && -f $T/farm/f.manifest.0005-0006.json ]] &&
  [[ ! -f $T/farm/f.manifest.json ]] && ok || bad "each task writes a fragment, none the whole manifest: $(ls "$T/farm")"
for f in "$T"/one/f_*; do cmp -s "$f" "$T/farm/$(basename "$f")" && ok || bad "$(basename "$f") differs from one run's"; done

out=$("$ET" turntable --merge "$T/farm" 2>&1) && grep -q "merged 3 fragments (frames 1-6 of 6)" <<<"$out" && ok || bad "merge: $out"
$PY - "$T/one/f.manifest.json" "$T/farm/f.manifest.json" <<'PY' && ok || bad "merged manifest equals one run's"
import json, os, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert b['kind'] == 'sequence' and b['status'] == 'complete', (b['kind'], b['status'])
base = lambda m: [(f['frame'], [os.path.basename(x) for x in f['files']], f['status']) for f in m['frames']]
assert base(a) == base(b), (base(a), base(b))
assert a['pixel_settings_hash'] == b['pixel_settings_hash']
for k in a['settings']:
    if k != 'outputs': assert a['settings'][k] == b['settings'][k], (k, a['settings'][k], b['settings'][k])
assert [m['range'] for m in b['merged_from']] == [[1, 2], [3, 4], [5, 6]], b['merged_from']
assert b['elapsed_s'] > 0
PY
# The merge is idempotent and can encode the movie.
if command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null; then
  "$ET" turntable --merge "$T/farm/f.manifest.json" --mp4 "$T/farm/turn.mp4" --quiet && [[ -s $T/farm/turn.mp4 ]] &&
    [[ $(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$T/farm/turn.mp4") == 6 ]] &&
    ok || bad "merge --mp4 encodes the 6 frames"
  expect_fail 2 "already exists" -- turntable --merge "$T/farm" --mp4 "$T/farm/turn.mp4"
fi

# 2. What the merge refuses, with one line naming the problem; nothing is written.
cp -r "$T/farm" "$T/gap"; rm -f "$T/gap/f.manifest.json" "$T/gap/f.manifest.0003-0004.json"
expect_fail 2 "frames 3-4 of 6 are missing" -- turntable --merge "$T/gap"
[[ ! -f $T/gap/f.manifest.json ]] && ok || bad "a refused merge writes no manifest"
# (fragments name their frames as the tasks wrote them: these tasks render into the folder itself)
for k in 1 2 3; do "$ET" turntable "${LOOK[@]}" --task $k --frames-per-task 2 --out "$T/cut/f_####.exr" || bad "cut task $k"; done
truncate -s 300 "$T/cut/f_0004.exr"
expect_fail 2 "frame 4: '.*f_0004.exr': " -- turntable --merge "$T/cut"
cp -r "$T/farm" "$T/int"
$PY - "$T/int/f.manifest.0003-0004.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1])); m['status'] = 'interrupted'; json.dump(m, open(sys.argv[1], 'w'))
PY
expect_fail 2 "is 'interrupted', not complete: run it again with --resume" -- turntable --merge "$T/int"
# A task rendered with another look (here: exposure) into the same folder.
mkdir -p "$T/mixed"; cp "$T"/farm/f_000[1-4].* "$T"/farm/f.manifest.000[13]-*.json "$T/mixed/"
"$ET" turntable "${LOOK[@]}" --set post.exposure=1 --range 5-6 --out "$T/mixed/f_####.exr" --out "$T/mixed/f_####.png" ||
  bad "mixed task"
expect_fail 2 "was rendered with other settings" -- turntable --merge "$T/mixed"
expect_fail 2 "no manifest fragments" -- turntable --merge "$T/one"
expect_fail 2 "takes only --manifest" -- turntable --merge "$T/farm" --size 32x32

# 3. Task arguments.
expect_fail 2 "make tasks 1..3" -- turntable "${LOOK[@]}" --task 4 --frames-per-task 2 --out "$T/e/f_####.exr"
expect_fail 2 "go together" -- turntable --preset "$SRC/presets/reference-sphere.json" --task 1 --frames-per-task 2 --out "$T/e/f_####.exr"
expect_fail 2 "not both" -- turntable "${LOOK[@]}" --task 1 --frames-per-task 2 --range 1-2 --out "$T/e/f_####.exr"
expect_fail 2 "encode the movie when merging" -- turntable "${LOOK[@]}" --range 1-2 --out "$T/e/f_####.png" --mp4 "$T/e/m.mp4"

# 4. Paths that are not UTF-8 (any name the OS accepts): the fragment is written and merges.
odd="$T/$(printf 'r\xe9nder')"
"$ET" turntable "${LOOK[@]}" --out "$odd/f_####.png" || bad "turntable into a Latin-1 folder"
$PY - "$odd/f.manifest.json" <<'PY' && ok || bad "non-UTF-8 paths are stored as bytes"
import json, sys
m = json.load(open(sys.argv[1].encode('utf-8', 'surrogateescape')))
f = m['frames'][0]['files'][0]
assert isinstance(f, dict) and bytes.fromhex(f['bytes']).endswith(b'r\xe9nder/f_0001.png'), f
PY
"$ET" turntable "${LOOK[@]}" --range 1-3 --out "$odd/g_####.png" && "$ET" turntable "${LOOK[@]}" --range 4-6 --out "$odd/g_####.png" &&
  "$ET" turntable --merge "$odd/g.manifest.json" --quiet && [[ -f "$odd/g.manifest.json" ]] && ok || bad "merge in a Latin-1 folder"

echo "farm: $passes passed, $fails failed"
[[ $fails -eq 0 ]]
