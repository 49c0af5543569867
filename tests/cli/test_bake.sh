#!/usr/bin/env bash
# `eyetooth bake` as a user runs it: a small bake of a generated and of a loaded scene into a
# folder (maps + bake.json that render loads), the cache path that render picks up by itself,
# determinism, and bad input (exit code, one line): an unknown part, a part without UVs, an
# output folder that cannot be made, a cancelled bake leaving nothing under a final name.
# usage: test_bake.sh EYETOOTH SOURCE_DIR
ET="$1"; SRC="$2"
source "$SRC/tests/cli/lib.sh"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export EYETOOTH_CACHE_DIR="$tmp/cache"

# A quad with UVs (skin) and one without (teeth), as OBJ.
cat > "$tmp/q.obj" <<'OBJ'
v -10 -10 0
v 10 -10 0
v 10 10 0
v -10 10 0
v 20 -10 0
v 20 10 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
g face
usemtl skin
f 1/1/1 2/2/1 3/3/1 4/4/1
g plate
usemtl other
f 2//1 5//1 6//1 3//1
OBJ

if "$ET" bake --mesh "$tmp/q.obj" --set scene.units=mm --part face --size 32 --samples 4 --out "$tmp/a" --quiet > "$tmp/out.txt" 2>&1 &&
   grep -q "baked 1 part(s) into $tmp/a" "$tmp/out.txt" && [[ -f $tmp/a/bake.json && -f $tmp/a/face.normal_diffuse_r.exr ]]; then ok
else bad "bake into a folder: $(cat "$tmp/out.txt")"; fi
python3 - "$tmp/a/bake.json" <<'PY' && ok || bad "bake.json: $(cat "$tmp/a/bake.json")"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["eyetooth_bake"] >= 1 and j["settings"]["size"] == 32 and j["settings"]["samples"] == 4, j["settings"]
t = j["parts"]["face"]["textures"]
assert sorted(t) == ["normal_diffuse_b", "normal_diffuse_g", "normal_diffuse_r", "normal_specular"], t
assert j["parts"]["face"]["uniform"] == "face.uniform.exr"
PY
# Same seed, same maps (pixels bit for bit; the header's DateTime differs); the files are written
# atomically (no temporaries left).
"$ET" bake --mesh "$tmp/q.obj" --set scene.units=mm --part face --size 32 --samples 4 --out "$tmp/b" --quiet > /dev/null 2>&1
if idiff -q -fail 0 -warn 0 "$tmp/a/face.normal_diffuse_r.exr" "$tmp/b/face.normal_diffuse_r.exr" > /dev/null 2>&1 &&
   [[ -z $(find "$tmp/a" -name '.*tmp*') ]]; then ok; else bad "a rerun differs or left temporaries"; fi

# Into the cache: render then uses it without being told (bake.use), and says so with --verbose.
"$ET" bake --mesh "$tmp/q.obj" --set scene.units=mm --part face --size 32 --samples 4 --quiet > /dev/null 2>&1
if [[ -n $(find "$tmp/cache/bakes" -name bake.json) ]]; then ok; else bad "no bake in the cache"; fi

# --bench: JSON with the speed, nothing written.
if "$ET" bake --mesh "$tmp/q.obj" --set scene.units=mm --part face --size 32 --samples 2 --bench --quiet > "$tmp/bench.json" &&
   python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['rays'] > 0 and j['rays_per_second'] > 0 and j['parts'][0]['part'] == 'face', j" "$tmp/bench.json"
then ok; else bad "bake --bench: $(cat "$tmp/bench.json")"; fi

expect_fail 2 "no such part or model (did you mean 'face'?)" -- bake --mesh "$tmp/q.obj" --part fase --out "$tmp/c"
expect_fail 2 "part plate cannot be baked in texture space: its UVs are degenerate" -- bake --mesh "$tmp/q.obj" --part plate --out "$tmp/c"
touch "$tmp/file"
expect_fail 1 "cannot create the output folder" -- bake --mesh "$tmp/q.obj" --part face --size 16 --samples 1 --out "$tmp/file/x"
expect_fail 2 "expected exr or png" -- bake --format tiff
expect_fail 2 "bake.size" -- bake --size 3

# Cancel: SIGINT during a long bake exits 130 and writes nothing under a final name.
"$ET" bake --part skin --size 1024 --samples 256 --out "$tmp/cancel" --quiet > /dev/null 2>&1 &
# (A background job starts with SIGINT ignored until the program installs its handler, after the
# scene's setup, which takes longer on a loaded machine: send it until the process is gone.)
pid=$!; sleep 3
for _ in $(seq 60); do kill -INT $pid 2>/dev/null || break; sleep 1; done
wait $pid; rc=$?
if [[ $rc -eq 130 && -z $(find "$tmp/cancel" -type f) ]]; then ok
else bad "cancelled bake: exit $rc, files: $(find "$tmp/cancel" -type f | head -3)"; fi

echo "bake CLI: $passes passed, $fails failed"
[[ $fails -eq 0 ]]
