#!/usr/bin/env bash
# `eyetooth compare` as a user runs it: known images (made with oiiotool: a flat grey beauty with
# a material layer, sclera left and iris right, and a copy whose right half is brighter) give
# known numbers in the table and the JSON; masks, --mask-from, --diff, PNG inputs, renders of the
# reference sphere (raster and path traced); and bad input (exit 2, one line): sizes, unknown
# mask names, a file with no material layer, an unreadable file, mixed linear and display files.
# usage: test_compare.sh EYETOOTH SOURCE_DIR
ET="$1"; SRC="$2"
source "$SRC/tests/cli/lib.sh"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# a: 16x8 linear grey 0.25, material.R = 2 (sclera) on the left half, 6 (iris) on the right.
# b: the same grey with the right half 0.75 (error 0.5 on the iris, 0 on the sclera), no layer.
oiiotool --pattern constant:color=0.25,0.25,0.25,1 16x8 4 --chnames R,G,B,A \
  --pattern constant:color=2 16x8 1 --fill:color=6 8x8+8+0 --chnames material.R --chappend -d float -o "$tmp/a.exr"
oiiotool --pattern constant:color=0.25,0.25,0.25,1 16x8 4 --fill:color=0.75,0.75,0.75,1 8x8+8+0 -d half -o "$tmp/b.exr"
oiiotool --pattern constant:color=0.25,0.25,0.25,1 8x8 4 -d half -o "$tmp/small.exr"
[[ -f $tmp/a.exr && -f $tmp/b.exr && -f $tmp/small.exr ]] || { echo "FAIL: oiiotool could not make the inputs"; exit 1; }

# json FILE PYTHON-ASSERTS: the JSON in FILE, as j, passes the asserts.
json_ok() { python3 -c "import json,sys,math; j=json.load(open(sys.argv[1])); $2" "$1"; }

# Identical files: no error, SSIM 1, every material of a's layer reported.
if "$ET" compare "$tmp/a.exr" "$tmp/a.exr" > "$tmp/same.txt" 2>&1 &&
   grep -Eq '^all +128 +0\.000000 +0\.000000 +0\.000000 +1\.0000$' "$tmp/same.txt" &&
   grep -Eq '^sclera +64 ' "$tmp/same.txt" && grep -Eq '^iris +64 ' "$tmp/same.txt"; then ok
else bad "compare a a: $(cat "$tmp/same.txt")"; fi

# Known differences: all = (0 + 0.5) / 2 = 0.25, RMSE sqrt(0.25 / 2); per material 0 and 0.5.
if "$ET" compare "$tmp/a.exr" "$tmp/b.exr" --json > "$tmp/ab.json" 2> "$tmp/err.txt" && json_ok "$tmp/ab.json" '
r = j["regions"]
assert j["width"] == 16 and j["height"] == 8 and j["exposure"] == 0 and j["materials_from"].endswith("a.exr"), j
assert list(r) == ["all", "foreground", "sclera", "iris"], list(r)
assert r["all"]["pixels"] == 128 and r["all"]["mae"] == 0.25 and abs(r["all"]["rmse"] - math.sqrt(0.125)) < 1e-12, r["all"]
assert r["all"]["max_abs"] == 0.5 and r["all"]["nonfinite"] == 0, r["all"]
assert r["sclera"]["pixels"] == 64 and r["sclera"]["mae"] == 0 and r["sclera"]["material_id"] == 2, r["sclera"]
assert r["iris"]["pixels"] == 64 and r["iris"]["mae"] == 0.5 and r["iris"]["rmse"] == 0.5, r["iris"]
assert 0 < r["iris"]["ssim"] < r["sclera"]["ssim"] < 1, r
'; then ok; else bad "compare a b --json: $(cat "$tmp/ab.json" "$tmp/err.txt")"; fi

# --mask restricts the report; a material the image lacks has 0 pixels and null numbers.
if "$ET" compare "$tmp/a.exr" "$tmp/b.exr" --mask material=iris --mask material=teeth --json > "$tmp/m.json" &&
   json_ok "$tmp/m.json" '
r = j["regions"]
assert list(r) == ["iris", "teeth"], list(r)
assert r["iris"]["mae"] == 0.5 and r["teeth"]["pixels"] == 0 and r["teeth"]["mae"] is None, r
'; then ok; else bad "compare --mask: $(cat "$tmp/m.json")"; fi

# b has no material layer: with --mask-from b only "all" is reported.
if "$ET" compare "$tmp/a.exr" "$tmp/b.exr" --mask-from b --json > "$tmp/fb.json" &&
   json_ok "$tmp/fb.json" 'assert list(j["regions"]) == ["all"] and j["materials_from"] is None, j'; then ok
else bad "compare --mask-from b: $(cat "$tmp/fb.json")"; fi

# --diff: |A-B| as EXR (0.5 at most), false colour as PNG; the table says where they went.
if "$ET" compare "$tmp/a.exr" "$tmp/b.exr" --diff "$tmp/d.exr" > "$tmp/d.txt" &&
   grep -q "wrote $tmp/d.exr" "$tmp/d.txt" && oiiotool "$tmp/d.exr" --printstats | grep -q 'Stats Max: 0.500000 0.500000 0.500000'
then ok; else bad "compare --diff d.exr: $(cat "$tmp/d.txt")"; fi
if "$ET" compare "$tmp/a.exr" "$tmp/b.exr" --diff "$tmp/d.png" --json > /dev/null && [[ -s $tmp/d.png ]] &&
   [[ -z $(find "$tmp" -name '.*tmp*') ]]; then ok; else bad "compare --diff d.png"; fi

# PNG inputs (display values): identical files, no error, SSIM 1.
oiiotool "$tmp/b.exr" -d uint8 -o "$tmp/b.png"
if "$ET" compare "$tmp/b.png" "$tmp/b.png" --json > "$tmp/png.json" &&
   json_ok "$tmp/png.json" 'r = j["regions"]["all"]; assert j["display"] == "srgb" and r["mae"] == 0 and r["ssim"] == 1, j'
then ok; else bad "compare png png: $(cat "$tmp/png.json")"; fi

# Renders of the reference sphere: s0 with render's AOVs (material.R among them), s1 a stop
# brighter and beauty only (--aovs none). From s1 only "all"; from s0 its one "generic" part.
if "$ET" render --preset "$SRC/presets/reference-sphere.json" --size 64x64 --out "$tmp/s0.exr" > /dev/null 2>&1 &&
   "$ET" render --preset "$SRC/presets/reference-sphere.json" --size 64x64 --set post.exposure=1 --aovs none --out "$tmp/s1.exr" > /dev/null 2>&1 &&
   "$ET" compare "$tmp/s1.exr" "$tmp/s0.exr" --json > "$tmp/s.json" && json_ok "$tmp/s.json" '
r = j["regions"]
assert list(r) == ["all"] and r["all"]["pixels"] == 64 * 64 and j["materials_from"] is None, r
assert r["all"]["mae"] > 0 and r["all"]["ssim"] < 1, r
' && "$ET" compare "$tmp/s1.exr" "$tmp/s0.exr" --mask-from b --json > "$tmp/s.json" && json_ok "$tmp/s.json" '
r = j["regions"]
assert list(r) == ["all", "foreground", "generic"] and 0 < r["generic"]["pixels"] < 64 * 64, r
'; then ok; else bad "compare two renders: $(cat "$tmp/s.json" 2>/dev/null)"; fi

# The use it exists for: the real-time render against the path-traced reference, whose EXR
# carries material.R (--mask-from b). The reference sphere is one "generic" part.
if "$ET" render --engine path --preset "$SRC/presets/reference-sphere.json" --size 32x32 --spp 4 --quiet --out "$tmp/p.exr" > /dev/null 2>&1 &&
   "$ET" render --preset "$SRC/presets/reference-sphere.json" --size 32x32 --out "$tmp/g.exr" > /dev/null 2>&1 &&
   "$ET" compare "$tmp/g.exr" "$tmp/p.exr" --mask-from b --json > "$tmp/gp.json" && json_ok "$tmp/gp.json" '
r = j["regions"]
assert list(r) == ["all", "foreground", "generic"] and j["materials_from"].endswith("p.exr"), r
assert r["all"]["pixels"] == 32 * 32 and 0 < r["generic"]["pixels"] == r["foreground"]["pixels"] < 32 * 32, r
assert r["generic"]["mae"] > 0 and r["generic"]["ssim"] < 1, r
'; then ok; else bad "compare raster vs path: $(cat "$tmp/gp.json" 2>/dev/null)"; fi

expect_fail 2 "sizes differ: '$tmp/a.exr' is 16x8, '$tmp/small.exr' is 8x8" -- compare "$tmp/a.exr" "$tmp/small.exr"
expect_fail 2 "unknown material (did you mean 'sclera'?); one of generic, sclera, teeth" -- compare "$tmp/a.exr" "$tmp/b.exr" --mask material=scelra
expect_fail 2 "expected material=NAME" -- compare "$tmp/a.exr" "$tmp/b.exr" --mask iris
expect_fail 2 "'$tmp/b.exr' has no material layer (material.R)" -- compare "$tmp/a.exr" "$tmp/b.exr" --mask material=iris --mask-from b
expect_fail 2 "'$tmp/none.exr': cannot read image" -- compare "$tmp/a.exr" "$tmp/none.exr"
expect_fail 2 "is a display image (PNG/JPEG)" -- compare "$tmp/b.png" "$tmp/b.exr"
expect_fail 2 "expected two images" -- compare "$tmp/a.exr"
expect_fail 2 "expected a or b" -- compare "$tmp/a.exr" "$tmp/b.exr" --mask-from c
expect_fail 2 "exposure 'lots': expected a number in \[-32, 32]" -- compare "$tmp/a.exr" "$tmp/b.exr" --exposure lots
expect_fail 2 "--diff: '$tmp/no/d.exr': directory" -- compare "$tmp/a.exr" "$tmp/b.exr" --diff "$tmp/no/d.exr"
if "$ET" compare --help | grep -q "usage: eyetooth compare A B"; then ok; else bad "compare --help"; fi

echo "compare CLI: $passes passed, $fails failed"
[[ $fails -eq 0 ]]
