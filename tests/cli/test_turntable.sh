#!/usr/bin/env bash
# eyetooth turntable as a user runs it: a 4-frame low-resolution turntable (EXR layers +
# PNG), 360° closure, the asynchronous and synchronous paths writing identical files,
# an interrupted run finished with --resume (frames identical to an uninterrupted run),
# MP4 through ffmpeg, and bad input (one-line error, exit 2, nothing written).
set -u
ET="$1"; SRC="$2"
T=$(mktemp -d); trap 'chmod -R u+w "$T"; rm -rf "$T"' EXIT
source "$(dirname "$0")/lib.sh"

# The eye model (textures at their smallest) at 64x48: every frame is different, and cheap.
# env.enabled=false: the environment prefilter costs 2-3 s per process on llvmpipe and
# nothing here depends on it. The camera is explicit (mm: the pair of eyes fills the frame)
# so the test does not follow the table's defaults.
LOOK=(--size 64x48 --set scene.model=eyes --set eye.texture_size=256 --set env.enabled=false --frames 4
      --camera-position 0,0,120 --camera-target 0,0,0)

# Reads what the test needs from EXR and PNG headers without extra tools.
cat > "$T/info.py" <<'PY'
import json, struct, sys
def exr(path):
    d = open(path, 'rb').read()
    assert d[:4] == b'\x76\x2f\x31\x01', 'not an EXR'
    i, chans, size = 8, [], None
    while d[i] != 0:
        name_end = d.index(b'\0', i); name = d[i:name_end].decode()
        type_end = d.index(b'\0', name_end + 1); typ = d[name_end + 1:type_end].decode()
        n = struct.unpack('<i', d[type_end + 1:type_end + 5])[0]; v = d[type_end + 5:type_end + 5 + n]
        if typ == 'chlist':
            j = 0
            while v[j] != 0:
                e = v.index(b'\0', j); chans.append(v[j:e].decode()); j = e + 1 + 16
        if name == 'dataWindow':
            x0, y0, x1, y1 = struct.unpack('<iiii', v); size = (x1 - x0 + 1, y1 - y0 + 1)
        i = type_end + 5 + n
    return chans, size
def png(path):
    d = open(path, 'rb').read()
    assert d[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
    w, h, depth, ctype = struct.unpack('>IIBB', d[16:26])
    return w, h, ctype  # colour type 2: RGB, 6: RGBA
cmd = sys.argv[1]
if cmd == 'exr':  # exr MANIFEST FILE...: beauty RGBA + depth.Z + every manifest channel, 64x48
    want = json.load(open(sys.argv[2]))['settings']['exr_channels']
    for f in sys.argv[3:]:
        chans, size = exr(f)
        assert size == (64, 48), (f, size)
        for c in ['R', 'G', 'B', 'A', 'depth.Z'] + want: assert c in chans, (f, c, chans)
        for c in chans: assert c in 'RGBA' or '.' in c, (f, 'layer channel without a layer name', c)
elif cmd == 'png':  # png W H CTYPE FILE...
    for f in sys.argv[5:]:
        assert png(f) == tuple(int(x) for x in sys.argv[2:5]), (f, png(f))
elif cmd == 'manifest':  # manifest FILE STATUS FRAMES_LISTED
    m = json.load(open(sys.argv[2]))
    assert m['status'] == sys.argv[3], m['status']
    assert len(m['frames']) == int(sys.argv[4]), len(m['frames'])
    assert m['gl']['renderer'] and m['eyetooth_version'] and m['pixel_settings_hash']
    assert all('total_ms' in f for f in m['frames'] if f['status'] == 'written')
PY
# The system python starts in 0.1 s; a pyenv shim can take a second under load.
PY=$(command -v /usr/bin/python3 || command -v python3)
PY3() { "$PY" "$T/info.py" "$@"; }
no_temps() { if ls -a "$1" | grep -q 'tmp'; then bad "temporary file left in $1: $(ls -a "$1" | grep tmp)"; else ok; fi; }

# 1. Four frames, EXR + PNG, asynchronous path (default), log lines when not a terminal.
mkdir -p "$T/a"
log=$("$ET" turntable "${LOOK[@]}" --out "$T/a/f_####.exr" --out "$T/a/f_####.png" 2>&1 >/dev/null) \
  && ok || bad "turntable a: $log"
[[ $(grep -c 'frame [0-9] done' <<<"$log") -eq 4 ]] && ok || bad "one log line per frame: $log"
PY3 exr "$T/a/f.manifest.json" "$T"/a/f_000{1,2,3,4}.exr && ok || bad "4 EXRs with the layers"
PY3 png 64 48 2 "$T"/a/f_000{1,2,3,4}.png && ok || bad "4 RGB PNGs"
PY3 manifest "$T/a/f.manifest.json" complete 4 && ok || bad "manifest a"
for f in 1 2 3; do cmp -s "$T/a/f_000$f.png" "$T/a/f_000$((f+1)).png" && bad "frames $f and $((f+1)) are identical" || ok; done
no_temps "$T/a"

# 2. Synchronous path, one frame past N: identical files, and frame N+1 = frame 1 at 360°.
mkdir -p "$T/b"
"$ET" turntable "${LOOK[@]}" --range 1-5 --no-async --quiet --out "$T/b/f_####.exr" --out "$T/b/f_####.png" \
  >/dev/null && ok || bad "turntable b"
for f in 1 2 3 4; do
  for x in exr png; do cmp -s "$T/a/f_000$f.$x" "$T/b/f_000$f.$x" && ok || bad "async and sync differ: frame $f .$x"; done
done
cmp -s "$T/b/f_0001.png" "$T/b/f_0005.png" && ok || bad "frame 5 of a 4-frame 360° turn differs from frame 1 (png)"
# 2b. The same with an exposure and a transparent background (EXR only: the asynchronous path
# writes it from the raw readback, exposing and clearing the background in half floats).
mkdir -p "$T/ta" "$T/ts"
for mode in ta ts; do
  extra=(); [[ $mode == ts ]] && extra=(--no-async)
  "$ET" turntable "${LOOK[@]}" --range 1-2 --transparent --set post.exposure=1.5 --quiet "${extra[@]}" \
    --out "$T/$mode/f_####.exr" >/dev/null && ok || bad "turntable $mode"
done
for f in 1 2; do cmp -s "$T/ta/f_000$f.exr" "$T/ts/f_000$f.exr" && ok || bad "async and sync differ: transparent exposed frame $f"; done
if command -v idiff >/dev/null; then  # EXR headers differ (eyetooth:frame): compare pixels
  idiff -q -a "$T/b/f_0001.exr" "$T/b/f_0005.exr" >/dev/null && ok || bad "frame 5 differs from frame 1 (exr)"
fi

# 3. Interrupted mid-way (synchronous: one frame in flight), then --resume.
# The log goes through a FIFO so the signal follows the "frame 1 done" line without a
# polling loop; frames take about 0.1 s, so under heavy load the signal can still arrive
# late: then the last frames are removed by hand so --resume has work either way.
mkdir -p "$T/c"
mkfifo "$T/c.fifo"
"$ET" turntable "${LOOK[@]}" --no-async --out "$T/c/f_####.exr" --out "$T/c/f_####.png" >/dev/null 2>"$T/c.fifo" &
pid=$!
: > "$T/c.err"
while IFS= read -r line; do
  printf '%s\n' "$line" >> "$T/c.err"
  [[ $line == *"frame 1 done"* ]] && kill -INT $pid
done < "$T/c.fifo"
wait $pid; rc=$?
if [[ $rc -eq 130 ]]; then
  ok
  [[ $(grep -c 'interrupted.*--resume' "$T/c.err") -eq 1 ]] && ok || bad "interrupt message: $(cat "$T/c.err")"
  PY3 manifest "$T/c/f.manifest.json" interrupted "$(ls "$T/c" | grep -c 'exr$')" && ok || bad "manifest c"
  if [[ -e "$T/c/f_0004.png" ]]; then
    echo "note: the signal arrived after the last frame had started; removing frames 3-4"
    rm -f "$T"/c/f_000[34].*
  fi
else
  bad "interrupted run exited $rc, expected 130 ($(cat "$T/c.err"))"
fi
no_temps "$T/c"
kept=$(( $(ls "$T/c" | grep -c 'exr$') - 1 ))  # 1..3 frames were written; frame 1 is cut below
head -c 400 "$T/a/f_0001.exr" > "$T/c/f_0001.exr"  # a truncated frame must be rendered again
expect_fail 2 "already exists.*--resume" -- turntable "${LOOK[@]}" --out "$T/c/f_####.exr" --out "$T/c/f_####.png"
out=$("$ET" turntable "${LOOK[@]}" --resume --out "$T/c/f_####.exr" --out "$T/c/f_####.png" 2>&1 >/dev/null) \
  && ok || bad "resume: $out"
if [[ $kept -gt 0 ]]; then
  grep -q "resuming: $kept of 4" <<<"$out" && ok || bad "resume kept the $kept valid frames only: $out"
else
  grep -q 'resuming' <<<"$out" && bad "nothing valid to keep, yet: $out" || ok
fi
for f in 1 2 3 4; do
  for x in exr png; do cmp -s "$T/a/f_000$f.$x" "$T/c/f_000$f.$x" && ok || bad "resumed frame $f .$x differs"; done
done
PY3 manifest "$T/c/f.manifest.json" complete 4 && ok || bad "manifest after resume"
no_temps "$T/c"
expect_fail 2 "other settings" -- turntable "${LOOK[@]}" --resume --set post.exposure=1 --out "$T/c/f_####.exr" --out "$T/c/f_####.png"

# 4. Supersampled, transparent, MP4 (when ffmpeg is installed).
mkdir -p "$T/m"
if command -v ffmpeg >/dev/null; then MP4=(--mp4 "$T/m/movies/t.mp4"); else MP4=(); fi  # a folder to be made
"$ET" turntable --size 64x48 --frames 2 --supersample 2 --transparent --quiet --turn camera \
  --set scene.model=sphere --camera-position 0,0,4 --camera-target 0,0,0 --set env.enabled=false \
  --out "$T/m/f_%02d.png" --out "$T/m/f_%02d.exr" "${MP4[@]}" >/dev/null && ok || bad "turntable m"
PY3 png 64 48 6 "$T/m/f_01.png" "$T/m/f_02.png" && ok || bad "transparent png is RGBA 64x48"
if [[ ${#MP4[@]} -gt 0 ]]; then
  [[ -s "$T/m/movies/t.mp4" ]] && head -c 12 "$T/m/movies/t.mp4" | grep -q ftyp && ok || bad "mp4 written (into a new folder)"
  if command -v ffprobe >/dev/null; then  # #15 item 12: tagged Rec.709 throughout
    tags=$(ffprobe -v error -select_streams v:0 -show_entries stream=color_space,color_transfer,color_primaries,color_range \
      -of default=noprint_wrappers=1 "$T/m/movies/t.mp4" | sort | tr '\n' ' ')
    [[ "$tags" == "color_primaries=bt709 color_range=tv color_space=bt709 color_transfer=bt709 " ]] && ok \
      || bad "mp4 colour tags: $tags"
  fi
fi
no_temps "$T/m"

# 4b. Cold = warm (#15 item 5): the same frames whether the texture cache was empty or full.
mkdir -p "$T/k1" "$T/k2"
EYETOOTH_CACHE_DIR="$T/cache" "$ET" turntable "${LOOK[@]}" --range 1-2 --quiet --out "$T/k1/f_####.exr" \
  --out "$T/k1/f_####.png" >/dev/null && ok || bad "cold-cache turntable"
[[ -n $(ls "$T/cache/textures") ]] && ok || bad "the cold run filled the cache"
EYETOOTH_CACHE_DIR="$T/cache" "$ET" turntable "${LOOK[@]}" --range 1-2 --quiet --out "$T/k2/f_####.exr" \
  --out "$T/k2/f_####.png" >/dev/null && ok || bad "warm-cache turntable"
for f in 1 2; do
  for x in exr png; do cmp -s "$T/k1/f_000$f.$x" "$T/k2/f_000$f.$x" && ok || bad "cold and warm cache differ: frame $f .$x"; done
done

# 5. Bad input: one line, exit 2, before any rendering.
mkdir -p "$T/e"
expect_fail 2 "no frame number" -- turntable "${LOOK[@]}" --out "$T/e/still.exr"
expect_fail 2 "unsupported '%'" -- turntable "${LOOK[@]}" --out "$T/e/f_%s.exr"
expect_fail 2 "more than one frame token" -- turntable "${LOOK[@]}" --out "$T/e/f_##_%04d.exr"
expect_fail 2 "unknown image extension" -- turntable "${LOOK[@]}" --out "$T/e/f_####.bmp"
"$ET" turntable --size 32x24 --frames 2 --set scene.model=sphere --set env.enabled=false --quiet --out "$T/new/sub/f_####.png" > /dev/null 2>&1 &&
  [[ -s $T/new/sub/f_0001.png || -s $T/new/sub/f_0000.png ]] && ok || bad "turntable into a new folder: $(ls -R "$T/new" 2>&1 | head -5)"
touch "$T/afile"
expect_fail 2 "cannot create the output folder" -- turntable "${LOOK[@]}" --out "$T/afile/f_####.exr"
expect_fail 2 "frame range '5-2'" -- turntable "${LOOK[@]}" --range 5-2 --out "$T/e/f_####.exr"
expect_fail 2 "frame range 'x'" -- turntable "${LOOK[@]}" --range x --out "$T/e/f_####.exr"
expect_fail 2 "frame count '0'" -- turntable --frames 0 --out "$T/e/f_####.exr"
expect_fail 2 "turns about y only" -- turntable "${LOOK[@]}" --axis x --out "$T/e/f_####.exr"
expect_fail 2 "not one of model" -- turntable "${LOOK[@]}" --turn head --out "$T/e/f_####.exr"
expect_fail 2 "exclude each other" -- turntable "${LOOK[@]}" --resume --overwrite --out "$T/e/f_####.exr"
expect_fail 2 "compression 'lzw'" -- turntable "${LOOK[@]}" --compression lzw --out "$T/e/f_####.exr"
# Lossy compressions and data layers (exrCompressionAltersChannel): Cryptomatte's ids would be
# destroyed, so dwaa is refused with it; the data layers it changes are named in a warning, and a
# PNG-only or lossless run warns about nothing.
expect_fail 2 "cryptomatte needs a compression that keeps its ids exact: dwaa changes CryptoMaterial00.R" -- \
  turntable "${LOOK[@]}" --compression dwaa --cryptomatte --out "$T/e/f_####.exr"
err=$("$ET" turntable "${LOOK[@]}" --range 1-1 --quiet --compression dwaa:45 --out "$T/dwa/f_####.exr" 2>&1 >/dev/null)
[[ $err == *"warning: compression dwaa changes the values of the data layers' normal.Y, material.R (lossy)"* ]] \
  && ok || bad "dwaa: no data-layer warning: $err"
oiiotool "$T/dwa/f_0001.exr" --ch normal.X,depth.Z -o "$T/dwa/kept.exr" >/dev/null 2>&1 && ok || bad "dwaa frame unreadable"
err=$("$ET" turntable "${LOOK[@]}" --range 1-1 --quiet --compression pxr24 --cryptomatte --out "$T/pxr/f_####.exr" 2>&1 >/dev/null)
[[ $? -eq 2 && $err == *"pxr24 changes CryptoMaterial00.R"* ]] && ok || bad "pxr24 + cryptomatte: $err"
for c in zip piz; do
  err=$("$ET" turntable "${LOOK[@]}" --range 1-1 --quiet --compression $c --out "$T/ll$c/f_####.exr" 2>&1 >/dev/null)
  [[ -z $err ]] && ok || bad "$c warned: $err"
done
err=$("$ET" turntable "${LOOK[@]}" --range 1-1 --quiet --compression dwaa --out "$T/dwp/f_####.png" 2>&1 >/dev/null)
[[ -z $err ]] && ok || bad "a PNG-only run warned about EXR layers: $err"
expect_fail 1 "none.exr.*no such file" -- turntable --frames 2 --size 32x24 --set env.path="$T/none.exr" --out "$T/e/f_#.png"
err=$(PATH=/nonexistent "$ET" turntable "${LOOK[@]}" --out "$T/e/f_####.png" --mp4 "$T/e/t.mp4" 2>&1); rc=$?
[[ $rc -eq 2 && "$err" == *"ffmpeg was not found on PATH"* ]] && ok || bad "missing ffmpeg: $rc $err"
if [[ $(id -u) -ne 0 ]]; then
  chmod 555 "$T/e"
  expect_fail 2 "not writable" -- turntable "${LOOK[@]}" --out "$T/e/f_####.exr"
  chmod 755 "$T/e"
elif command -v setpriv >/dev/null && setpriv --reuid=65534 --regid=65534 --clear-groups "$ET" --version >/dev/null 2>&1
then  # root writes anywhere: check as nobody instead (when nobody can run the build)
  U=$(mktemp -d); chmod 555 "$U"
  err=$(setpriv --reuid=65534 --regid=65534 --clear-groups "$ET" turntable "${LOOK[@]}" --out "$U/f_####.exr" 2>&1 >/dev/null)
  rc=$?
  [[ $rc -eq 2 && "$err" == *"is not writable"* && -z $(ls -A "$U") ]] && ok || bad "unwritable folder (as nobody): $rc $err"
  rmdir "$U"
fi
[[ -z $(ls -A "$T/e") ]] && ok || bad "bad input left files: $(ls -A "$T/e")"

echo "turntable: $passes passed, $fails failed"
[[ $fails -eq 0 ]]
