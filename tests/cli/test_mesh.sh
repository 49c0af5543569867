#!/usr/bin/env bash
# `eyetooth mesh` as a user runs it: convert (with blendshapes) and read back, info as text
# and JSON, generate, the shipped head, and bad usage / bad input (exit code, one line).
# usage: test_mesh.sh EYETOOTH SOURCE_DIR
ET="$1"; SRC="$2"
source "$SRC/tests/cli/lib.sh"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

cat > "$tmp/q.mtl" <<'MTL'
newmtl skin
Kd 0.8 0.6 0.5
newmtl teeth
Kd 0.9 0.9 0.9
MTL
quads() {  # $1: z of vertex 6 (cm)
  printf 'mtllib q.mtl\nv 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nv 20 0 0\nv 20 10 %s\n' "$1"
  printf 'usemtl skin\nf 1 2 3 4\nusemtl teeth\nf 2 5 6 3\n'
}
quads 0 > "$tmp/q.obj"
mkdir "$tmp/shapes"; quads 2 > "$tmp/shapes/lift.obj"

if "$ET" mesh convert "$tmp/q.obj" --blendshapes "$tmp/shapes" --units cm --out "$tmp/q.glb" > "$tmp/out.txt" 2>&1 &&
   grep -q "2 parts, 4 triangles, 1 blendshapes" "$tmp/out.txt" && [[ -s $tmp/q.glb ]]; then ok
else bad "mesh convert: $(cat "$tmp/out.txt")"; fi

if "$ET" mesh info "$tmp/q.glb" --json > "$tmp/info.json" &&
   python3 - "$tmp/info.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert [p["name"] for p in j["parts"]] == ["skin", "teeth"], j["parts"]
assert j["blendshapes"] == ["lift"], j["blendshapes"]
assert j["units"] == "m" and not j["units_guessed"], j
assert abs(j["extent_mm"] - 200.0) < 1e-3, j["extent_mm"]   # 20 cm
assert j["parts"][1]["blendshapes"][0]["name"] == "lift"
assert j["materials"][0]["name"] == "skin"
PY
then ok; else bad "mesh info --json: $(cat "$tmp/info.json")"; fi

out=$("$ET" mesh info "$tmp/q.obj" 2>&1)
if grep -q "units        cm (guessed from the size; largest side 20 cm = 200 mm)" <<<"$out"; then ok
else bad "mesh info prints the unit guess: $out"; fi

out=$("$ET" mesh info "$SRC/assets/ict-facekit/ict-head.glb" 2>&1)
if grep -q "parts        12, 52220 triangles" <<<"$out" && grep -q "blendshapes  17" <<<"$out" &&
   grep -q "load time" <<<"$out"; then ok
else bad "mesh info of the shipped head: $out"; fi

if "$ET" mesh generate "$tmp/g.obj" --triangles 1000 > /dev/null &&
   "$ET" mesh info "$tmp/g.obj" 2> "$tmp/warn.txt" | grep -q "parts        1," &&
   grep -q "eyetooth: warning: '$tmp/g.obj': dropped" "$tmp/warn.txt"; then ok
else bad "mesh generate + info (degenerate pole triangles are a warning): $(cat "$tmp/warn.txt")"; fi

printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' > "$tmp/oor.obj"
printf 'v 0 0 0\nv 1 0 0\n' > "$tmp/short.obj"
mkdir "$tmp/bad"; cp "$tmp/short.obj" "$tmp/bad/"
mkdir "$tmp/dir.glb"
expect_fail 2 "'$tmp/nope.obj': no such file" -- mesh info "$tmp/nope.obj"
expect_fail 2 "'$tmp/oor.obj': face 1 refers to vertex 9, but the file has 3" -- mesh info "$tmp/oor.obj"
expect_fail 2 "blendshape has 2 vertices, but the base mesh '$tmp/q.obj' has 6" -- \
  mesh convert "$tmp/q.obj" --blendshapes "$tmp/bad" --out "$tmp/x.glb"
expect_fail 2 "expected a .glb file" -- mesh convert "$tmp/q.obj" --out "$tmp/x.gltf"
expect_fail 2 "out OUT.glb is required" -- mesh convert "$tmp/q.obj"
expect_fail 2 "folder '$tmp/none' does not exist" -- mesh convert "$tmp/q.obj" --out "$tmp/none/x.glb"
expect_fail 2 "units 'yards': expected auto, mm, cm, m or in" -- mesh info "$tmp/q.obj" --units yards
expect_fail 2 "subdivide '7': expected 0, 1, 2 or 3" -- mesh info "$tmp/q.obj" --subdivide 7
expect_fail 2 "mesh frobnicate: unknown action" -- mesh frobnicate "$tmp/q.obj"
expect_fail 2 "expected one file" -- mesh info
expect_fail 1 "'$tmp/dir.glb'" -- mesh convert "$tmp/q.obj" --out "$tmp/dir.glb"

echo "mesh CLI: $passes passed, $fails failed"
[[ $fails -eq 0 ]]
