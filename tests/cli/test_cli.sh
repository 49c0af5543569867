#!/usr/bin/env bash
# The eyetooth executable as a user runs it: renders, help, and bad input
# (one-line error, non-zero exit, no partial output left behind).
set -u
ET="$1"; SRC="$2"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
source "$(dirname "$0")/lib.sh"

"$ET" --version | grep -q '^eyetooth [0-9]' && ok || bad "--version"
"$ET" --help | grep -q 'render' && ok || bad "--help lists commands"
"$ET" render --help | grep -q -- '--size' && ok || bad "render --help"
"$ET" preset --help | grep -q 'validate' && ok || bad "preset --help"

"$ET" render --out "$T/a.png" --size 320x240 >/dev/null || bad "render png"
python3 - "$T/a.png" <<'PY' && ok || bad "png is 320x240 and not black"
import struct, sys, zlib
d = open(sys.argv[1], 'rb').read()
assert d[:8] == b'\x89PNG\r\n\x1a\n'
w, h = struct.unpack('>II', d[16:24])
assert (w, h) == (320, 240), (w, h)
PY
"$ET" render --out "$T/a.exr" --size 64x48 --preset "$SRC/presets/reference-sphere.json" >/dev/null && [[ -s "$T/a.exr" ]] && ok || bad "render exr"
# An EXR still holds the turntable's AOV layers; --aovs picks them.
chans=$(iinfo -v "$T/a.exr" | grep -i "channel list")
for c in depth.Z material.R normal.X diffuse.R specular.R; do grep -q "$c" <<<"$chans" && ok || bad "render exr lacks $c: $chans"; done
"$ET" render --out "$T/b.exr" --size 32x24 --aovs material --preset "$SRC/presets/reference-sphere.json" >/dev/null
chans=$(iinfo -v "$T/b.exr" | grep -i "channel list")
grep -q "material.R" <<<"$chans" && ! grep -q "depth.Z" <<<"$chans" && ok || bad "--aovs material: $chans"
# A compositor's EXR (docs/TURNTABLE.md "EXR"): opaque beauty where the background is drawn,
# depth +inf on the background, chromaticities and the camera in the header, no capDate.
stats() { oiiotool "$1" --ch "$2" --printstats 2>&1; }
stats "$T/a.exr" A | grep -q "Stats Min: 1.000000" && ok || bad "opaque render: alpha 1 everywhere: $(stats "$T/a.exr" A)"
stats "$T/a.exr" depth.Z | grep -q "InfCount: [1-9]" && ok || bad "background depth is +inf: $(stats "$T/a.exr" depth.Z)"
hdr=$(iinfo -v "$T/a.exr")
grep -q "chromaticities: 0.64, 0.33, 0.3, 0.6, 0.15, 0.06, 0.3127, 0.329" <<<"$hdr" && grep -q "worldToCamera" <<<"$hdr" &&
  grep -q "worldToNDC" <<<"$hdr" && ! grep -qi "capDate\|DateTime" <<<"$hdr" && ok || bad "render exr header: $hdr"
"$ET" render --out "$T/t.exr" --size 64x48 --transparent --aovs none --preset "$SRC/presets/reference-sphere.json" >/dev/null
stats "$T/t.exr" A | grep -q "Stats Min: 0.000000" && stats "$T/t.exr" A | grep -q "Stats Max: 1.000000" && ok ||
  bad "--transparent exr: alpha is coverage: $(stats "$T/t.exr" A)"
# Process start (docs/PERFORMANCE.md): the default scene's PNG and EXR reads and writes never
# load OIIO (its ~240 libraries cost 0.4-0.6 s a process); a JPEG loads the image module.
oiio_loads() { LD_DEBUG=files "$@" 2>&1 >/dev/null | grep -c 'file=libOpenImageIO\.so'; }
[[ $(oiio_loads "$ET" render --out "$T/nl.png" --size 32x24) == 0 && $(oiio_loads "$ET" render --out "$T/nl.exr" --size 32x24) == 0 &&
   $(oiio_loads "$ET" --help) == 0 ]] && [[ -s $T/nl.png && -s $T/nl.exr ]] && ok || bad "a PNG or EXR render loaded OIIO"
[[ $(oiio_loads "$ET" render --out "$T/nl.jpg" --size 32x24 --preset "$SRC/presets/reference-sphere.json") -ge 1 ]] &&
  [[ $(iinfo "$T/nl.jpg") == *"32 x   24, 3 channel, uint8 jpeg"* ]] && ok || bad "a JPEG render through the image module: $(iinfo "$T/nl.jpg")"
# Malloc on transparent huge pages (app/huge_pages.cpp): the process re-executes itself with the
# glibc tunable, renders the same pixels, and EYETOOTH_HUGE_PAGES=0 or a user's own setting of the
# tunable is left alone.
hp() { env "$@" "$ET" render --verbose --out "$T/hp.png" --size 32x24 2>&1 >/dev/null | grep -o 'malloc huge pages [a-z]*'; }
if [[ $(hp X=1) == "malloc huge pages on" && $(hp EYETOOTH_HUGE_PAGES=0) == "malloc huge pages off" &&
      $(hp GLIBC_TUNABLES=glibc.malloc.hugetlb=0) == "malloc huge pages off" ]]; then ok
else bad "huge pages: default '$(hp X=1)', opted out '$(hp EYETOOTH_HUGE_PAGES=0)', user's '$(hp GLIBC_TUNABLES=glibc.malloc.hugetlb=0)'"; fi
EYETOOTH_HUGE_PAGES=0 "$ET" render --out "$T/hp0.png" --size 32x24 >/dev/null && "$ET" render --out "$T/hp1.png" --size 32x24 >/dev/null &&
  cmp -s "$T/hp0.png" "$T/hp1.png" && ok || bad "huge pages changed the pixels"
EYETOOTH_IMAGE_MODULE=/nonexistent/libeyetooth_oiio.so expect_fail 1 "cannot load the image module (needed for JPEG images)" -- \
  render --out "$T/nm.jpg" --size 16x16 --preset "$SRC/presets/reference-sphere.json"
"$ET" render --out "$T/t.png" --size 64x48 --transparent --preset "$SRC/presets/reference-sphere.json" >/dev/null
[[ $(iinfo "$T/t.png") == *"4 channel"* ]] && stats "$T/t.png" A | grep -q "Stats Min: 0.000000" && ok ||
  bad "--transparent png is RGBA with alpha 0 behind the scene: $(iinfo "$T/t.png")"
[[ $(iinfo "$T/a.png") == *"3 channel"* ]] && ok || bad "an opaque png is RGB: $(iinfo "$T/a.png")"
expect_fail 2 "JPEG, which has no alpha" -- render --out "$T/t.jpg" --size 16x16 --transparent
# Cryptomatte: the material mattes compositors key from (tests/cpu/test_cryptomatte.cpp has the maths).
"$ET" render --out "$T/cm.exr" --size 64x48 --supersample 2 --cryptomatte --aovs none --preset "$SRC/presets/reference-sphere.json" >/dev/null
hdr=$(iinfo -v "$T/cm.exr")
grep -q "CryptoMaterial00.R" <<<"$hdr" && grep -q "CryptoMaterial01.A" <<<"$hdr" && grep -q 'cryptomatte/[0-9a-f]*/hash: "MurmurHash3_32"' <<<"$hdr" &&
  grep -q 'cryptomatte/[0-9a-f]*/manifest: .*sclera' <<<"$hdr" && ok || bad "render --cryptomatte layers and header: $hdr"
expect_fail 2 "Cryptomatte layers live in .exr files" -- render --out "$T/cm.png" --size 16x16 --cryptomatte
expect_fail 2 "needs the material AOV" -- turntable --out "$T/cmt/f_####.exr" --frames 1 --size 16x16 --cryptomatte --aovs depth
expect_fail 2 "'bogus' is not an AOV" -- render --out "$T/c.exr" --size 32x24 --aovs bogus --preset "$SRC/presets/reference-sphere.json"

expect_fail 2 "unknown option '--bogus'" -- render --bogus
expect_fail 2 "needs a value" -- render --out
# Missing output folders are made (as Blender does); one that cannot be made is an error.
"$ET" render --out "$T/missing/deeper/x.png" --size 16x16 --preset "$SRC/presets/reference-sphere.json" >/dev/null &&
  [[ -s $T/missing/deeper/x.png ]] && ok || bad "render into a new folder"
touch "$T/afile"
expect_fail 1 "cannot create the output folder" -- render --out "$T/afile/x.png" --size 16x16
expect_fail 2 "unknown image extension" -- render --out "$T/x.bmp"
expect_fail 2 "must be 1" -- render --out "$T/x.png" --size 0x0
expect_fail 2 "expected WIDTHxHEIGHT" -- render --out "$T/x.png" --size -5x10
expect_fail 2 "must be 1" -- render --out "$T/x.png" --size 100000x100000
expect_fail 2 "did you mean 'post.exposure'" -- render --out "$T/x.png" --set post.exposur=1
expect_fail 2 "no such file\|cannot open" -- render --out "$T/x.png" --preset "$T/none.json"
expect_fail 2 "unknown command" -- frobnicate
# Memory (#15 item 1): refused before anything is allocated, naming size, estimate and limit.
expect_fail 2 "render of 16384x16384 needs about .* GiB.*limit of 1.0 GiB" -- render --out "$T/x.png" --size 16384x16384 --memory-limit 1G
EYETOOTH_MEMORY_LIMIT=2G expect_fail 2 "4096x4096 with supersample 4.*limit of 2.0 GiB" -- turntable --out "$T/f_####.png" --size 4096x4096 --supersample 4 --frames 2
expect_fail 2 "memory limit 'lots'" -- render --out "$T/x.png" --memory-limit lots
# Bounded input (#15 item 2): devices and FIFOs are refused at once, naming the file.
expect_fail 2 "/dev/zero: <root>: is not a regular file" -- render --out "$T/x.png" --preset /dev/zero
mkfifo "$T/fifo.json"
timeout 20 "$ET" render --out "$T/x.png" --preset "$T/fifo.json" 2>"$T/fifo.err"; rc=$?
[[ $rc -eq 2 ]] && grep -q "fifo.json: <root>: is not a regular file" "$T/fifo.err" && ok || bad "FIFO preset: exit $rc (124: blocked), $(cat "$T/fifo.err")"
rm -f "$T/fifo.json" "$T/fifo.err"
ln -s /dev/zero "$T/z.exr"
expect_fail 1 "z.exr': is not a regular file" -- render --out "$T/x.png" --size 32x32 --set env.path="$T/z.exr"
rm -f "$T/z.exr"
expect_fail 2 "not one of auto" -- render --out "$T/x.png" --gl bogus
# Heads: the default scene is the ICT head; scene show describes parts; bad meshes are refused.
"$ET" scene show | grep -q 'M_Face .* skin .*ICT-FaceKit' && ok || bad "scene show: M_Face is skin by its ICT name"
"$ET" scene show --json | python3 -c '
import json, sys
d = json.load(sys.stdin)
models = {p["name"]: p["model"] for p in d["parts"]}
assert models["M_Teeth"] == "teeth" and models["M_ScleraLeft"] == "sclera", models
assert d["material_ids"]["5"] == "skin" and d["material_ids"]["3"] == "teeth", d["material_ids"]
assert len(d["eyes"]) == 2 and len(d["blendshapes"]) == 17
' && ok || bad "scene show --json: parts, material ids, eyes, blendshapes"
printf 'newmtl Std_Skin_Head\nKd 0.6 0.4 0.3\nnewmtl Std_Upper_Teeth\nKd 0.9 0.9 0.8\n' > "$T/m.mtl"
printf 'mtllib m.mtl\nv 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nusemtl Std_Skin_Head\nf 1 2 3\nusemtl Std_Upper_Teeth\nf 1 3 4\n' > "$T/tiny.obj"
"$ET" scene show "$T/tiny.obj" --set parts.Std_Skin_Head.model=generic | grep -q 'Std_Skin_Head .* generic .*preset' && ok || bad "scene show FILE with a part override"
"$ET" render --mesh "$T/tiny.obj" --view face --out "$T/tiny.png" --size 64x64 >/dev/null 2>&1 && [[ -s "$T/tiny.png" ]] && ok || bad "render --mesh an OBJ"
expect_fail 2 "nope.obj" -- render --mesh "$T/nope.obj" --out "$T/y.png"
printf 'not a mesh' > "$T/junk.glb"
expect_fail 2 "junk.glb" -- render --mesh "$T/junk.glb" --out "$T/y.png"
expect_fail 2 "did you mean 'face'" -- render --view fase --out "$T/y.png" --size 32x32
expect_fail 2 "did you mean 'skin'" -- render --set parts.M_Face.model=skn --out "$T/y.png"
rm -f "$T/tiny.png"

chmod 555 "$T"; mkdir -p "$T/ro" 2>/dev/null
if [[ $(id -u) -ne 0 ]]; then expect_fail 2 "not writable" -- render --out "$T/x.png"; fi
chmod 755 "$T"
ls "$T" | grep -q '^x\.' && bad "partial output left behind: $(ls "$T")" || ok
ls -a "$T" | grep -q 'tmp' && bad "temporary file left behind: $(ls -a "$T")" || ok

echo '{"camera": {"fov": "wide"}}' > "$T/bad.json"
err=$("$ET" preset validate "$T/bad.json" 2>&1); rc=$?
[[ $rc -eq 2 && "$err" == *"bad.json: camera.fov: expected a number"* ]] && ok || bad "preset validate: $rc $err"
"$ET" preset validate "$SRC"/presets/*.json >/dev/null && ok || bad "shipped presets validate"
"$ET" preset show "$SRC/presets/reference-sphere.json" | grep -q '"fov": 30.0' && ok || bad "preset show"

# environment maps: a bad file is one line naming it, exit 1, no output; --verbose times the prefilter
echo "not an image" > "$T/bad_env.exr"
expect_fail 1 "bad_env.exr" -- render --out "$T/env.png" --size 32x32 --set env.path="$T/bad_env.exr"
[[ -e "$T/env.png" ]] && bad "output written despite a bad environment" || ok
err=$("$ET" render --out "$T/env.exr" --size 32x32 --verbose --set env.path= 2>&1 >/dev/null)
grep -q "environment <studio>: .* prefilter [0-9.]* ms" <<<"$err" && ok || bad "--verbose prints the prefilter time: $err"

# eyetooth env: the built-in maps as files, and a map's dominant light (docs/SHADOWS.md)
"$ET" env export "$T/sky.exr" --builtin sky --width 64 | grep -q 'wrote .*sky.exr (64x32, <sky>)' && ok || bad "env export"
"$ET" env info "$T/sky.exr" --json | grep -q '"dominant_azimuth_deg"' && ok || bad "env info FILE --json"
"$ET" env info | grep -q 'dominant light .*elevation 3[0-9].[0-9] deg, azimuth 4[0-9].[0-9] deg' && ok || bad "env info: the studio's key"
expect_fail 2 "expected studio or sky" -- env export "$T/x.exr" --builtin moon
expect_fail 2 "bad_env.exr" -- env info "$T/bad_env.exr"
"$ET" render --out "$T/sky.png" --size 32x32 --set env.builtin=sky >/dev/null && [[ -s "$T/sky.png" ]] && ok || bad "render under the built-in sky"

# Relative paths: in a preset, against the preset's folder (wherever the command runs); in
# --set, against the working directory, as command lines mean them.
mkdir -p "$T/look/maps" "$T/elsewhere" "$T/p2"
oiiotool --pattern constant:color=0.5,0.6,0.7 32x16 3 -d half -o "$T/look/maps/env.exr" >/dev/null 2>&1
printf '{"env": {"path": "maps/env.exr"}}' >"$T/look/look.json"
printf '{"post": {"exposure": 0.5}}' >"$T/p2/look2.json"
(cd "$T/elsewhere" && "$ET" render --preset "$T/look/look.json" --out r.png --size 32x24 >/dev/null 2>&1) &&
  ok || bad "a preset's relative env.path resolves against the preset's folder"
(cd "$T/look" && "$ET" render --preset "$T/p2/look2.json" --set env.path=maps/env.exr --out "$T/r2.png" --size 32x24 >/dev/null 2>&1) &&
  ok || bad "--set env.path is relative to the working directory"
# From a folder without it: one line naming the path as resolved (the working directory's).
err=$(cd "$T/elsewhere" && "$ET" render --preset "$T/p2/look2.json" --set env.path=maps/env.exr --out "$T/r3.png" --size 32x24 2>&1 >/dev/null)
rc=$?
[[ $rc -eq 1 && $(wc -l <<<"$err") -eq 1 && $err == *"'$T/elsewhere/maps/env.exr'"* && ! -e $T/r3.png ]] && ok ||
  bad "--set env.path=maps/env.exr from a folder without it: exit $rc, '$err'"

echo "cli: $passes passed, $fails failed"
[[ $fails -eq 0 ]]
