#!/usr/bin/env bash
# The editor as a user runs it, in a real GLFW window under Xvfb (Mesa): an
# action script (the same code paths as the widgets) edits, undoes, saves and
# takes screenshots; the files are then checked with the CLI and oiiotool.
set -u
ET=$(realpath "$1"); SRC=$(realpath "$2")
# One X server for the whole test: the script re-runs itself under xvfb-run. The inner run
# writes its result to a file because xvfb-run's own clean-up can fail (exit 5) after it.
if [[ -z "${EYETOOTH_XVFB_RESULT:-}" ]]; then
  if ! command -v xvfb-run >/dev/null; then echo "xvfb-run not installed: skipping"; exit 77; fi
  result=$(mktemp)
  EYETOOTH_XVFB_RESULT="$result" xvfb-run -a -s "-screen 0 1280x800x24" bash "$0" "$@"
  rc=$?
  code=$(cat "$result" 2>/dev/null); rm -f "$result"
  exit "${code:-$rc}"
fi
finish() { echo "editor: $passes passed, $fails failed"; [[ $fails -eq 0 ]]; echo $? > "$EYETOOTH_XVFB_RESULT"; }
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
mkdir -p "$T/work" "$T/config"
cd "$T/work"
export XDG_CONFIG_HOME="$T/config"
# A cache of the test's own (generated textures, environments, the editor's program record):
# nothing the user's sessions left there changes what the test sees, and the test leaves nothing
# in theirs. Its first session fills it.
export EYETOOTH_CACHE_DIR="$T/cache"
# Mesa's shader cache too (llvmpipe's compiled variants): section 0's first start then always
# meets an empty one and warms it (app/editor/shader_warmup.h), whatever the machine ran before
# and wherever its home is; the later sessions draw from it.
export MESA_SHADER_CACHE_DIR="$T/mesa"
fails=0; passes=0
ok()  { passes=$((passes+1)); }
bad() { echo "FAIL: $*"; fails=$((fails+1)); }

# The window is 1280x800 on a 1280x800 screen: the viewport's size follows from the layout.
edit() { timeout 180 "$ET" edit --size 1280x800 "$@"; }
stat_of() { oiiotool --stats "$1" | sed -n "s/^ *Stats $2: //p" | awk '{print $1, $2, $3}'; }
# Runs the session script $T/NAME.txt (it takes the window screenshot $T/NAME.png) and sets
# face_stat to statistic STAT of the window's face region (300x300 at 250,200: inside the
# viewport); a failed session is a failure of its own.
window_face_stat() {
  local out rc
  out=$(edit "$START" --no-config --script "$T/$1.txt" 2>&1); rc=$?
  [[ $rc -eq 0 ]] && ok || bad "$1 session exited $rc: $out"
  oiiotool "$T/$1.png" --cut 300x300+250+200 -o "$T/$1_face.png" >/dev/null 2>&1
  face_stat=$(stat_of "$T/$1_face.png" "$2")
}
png_size() { python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); assert d[:8]==b'\x89PNG\r\n\x1a\n'; print('%dx%d' % struct.unpack('>II', d[16:24]))" "$1"; }

# The starting look: the shipped default with post.exposure pinned to 0, so
# the test does not depend on what presets/default.json says.
START="$T/start.json"
"$ET" preset show "$SRC/presets/default.json" > "$T/default_resolved.json"
python3 - "$T/default_resolved.json" "$START" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d.setdefault("post", {})["exposure"] = 0.0
json.dump(d, open(sys.argv[2], "w"), indent=2)
PY
CAMPOS=$(python3 -c "import json,sys; print(','.join(repr(float(x)) for x in json.load(open(sys.argv[1]))['camera']['position']))" "$START")

# ---- 0. a first start's shader warm-up (app/editor/shader_warmup.h) ------------------------
# The test's cache has no stamp: the editor runs `eyetooth warm` twice (the look, its interaction
# frames) and draws once they end; the stamp makes the next start skip it.
printf 'wait-scene\nquit\n' > "$T/warm.txt"
out=$(edit "$START" --no-config --verbose --script "$T/warm.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "warm-up session exited $rc: $out"
grep -q "compiling shaders in 2 processes" <<<"$out" && grep -q "shaders compiled in" <<<"$out" && ok ||
  bad "a first start warms its shaders: $out"
compgen -G "$T/cache/programs/warm-*.txt" >/dev/null && ok || bad "no warm-up stamp in $T/cache/programs"
grep -q "warm: the look at" "$T/cache/programs/warm.log" && grep -q "warm: interaction frame" "$T/cache/programs/warm.log" &&
  ok || bad "the warm-up's log: $(cat "$T/cache/programs/warm.log")"
# With no record of a last session's programs, the children's are built ahead of the first frame
# (their records read, then gone); the session's own record is written at its end.
grep -qE "edit: [1-9][0-9]* programs the warm-up used, built ahead" <<<"$out" && ! compgen -G "$T/cache/programs/warm-programs-*" >/dev/null &&
  [[ -s $T/cache/programs/editor.txt ]] && ok || bad "a first start did not build the warm-up's programs ahead: $out"
grep -q "the warm-up frame begins, 0 of the warm-up's programs left to build" <<<"$out" &&
  ok || bad "the warm-up frame did not wait for the warm-up's programs: $out"
out=$(edit "$START" --no-config --verbose --script "$T/warm.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ! grep -q "compiling shaders" <<<"$out" && ok || bad "a second start warmed again ($rc): $out"
# Mesa's cache cleared (its folder is made again by the editor's own GL context): the stamp is
# stale, and the next start warms again.
rm -rf "$T/mesa"
out=$(edit "$START" --no-config --verbose --script "$T/warm.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && grep -q "compiling shaders in 2 processes" <<<"$out" && ok || bad "a cleared Mesa cache did not warm again ($rc): $out"
out=$(EYETOOTH_CACHE_DIR="$T/cache-nowarm" edit "$START" --no-config --verbose --no-shader-warmup --script "$T/warm.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ! grep -q "compiling shaders" <<<"$out" && ! compgen -G "$T/cache-nowarm/programs/warm-*" >/dev/null &&
  ok || bad "--no-shader-warmup warmed ($rc): $out"

# ---- 1. edit, undo/redo, save, screenshots ---------------------------------------------
cat > "$T/session.txt" <<SCRIPT
wait 2
expect post.exposure 0
set post.exposure 1.5
expect-undo 1
screenshot $T/bright.png
undo
expect post.exposure 0
expect-dirty no
screenshot $T/base.png
redo
expect post.exposure 1.5
expect-dirty yes
save $T/saved.json
expect-dirty no
# A bad preset reports every problem and leaves the look as it was.
open-bad-placeholder
quit
SCRIPT
printf '{"camera": {"fov": "wide"}, "post": {"exposur": 1}}' > "$T/bad.json"
sed -i "s|^open-bad-placeholder\$|drop $T/bad.json\nexpect-error camera.fov: expected a number\nexpect post.exposure 1.5\nexpect-dirty no|" "$T/session.txt"
out=$(edit "$START" --no-config --script "$T/session.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "session exited $rc: $out"
grep -q "bad.json: post.exposur: unknown key" <<<"$out" && ok || bad "every preset problem is reported: $out"

"$ET" preset validate "$T/saved.json" >/dev/null && ok || bad "saved preset validates"
"$ET" preset show "$T/saved.json" | grep -q '"exposure": 1.5' && ok || bad "saved preset has post.exposure 1.5"

size=$(sed -n "s|^screenshot $T/bright.png (\([0-9]*x[0-9]*\))\$|\1|p" <<<"$out")
[[ -n "$size" ]] && ok || bad "screenshot reported its size: $out"
w=${size%x*}; h=${size#*x}
[[ -n "$size" && $w -ge 700 && $h -ge 600 ]] && ok || bad "viewport screenshot is most of the window: $size"
[[ "$(png_size "$T/bright.png")" == "$size" && "$(png_size "$T/base.png")" == "$size" ]] && ok || bad "PNGs are $size"
read -r r g b <<<"$(stat_of "$T/base.png" StdDev)"
awk -v r="$r" 'BEGIN { exit !(r > 5) }' && ok || bad "screenshot is not blank (stddev $r)"
read -r r1 _ _ <<<"$(stat_of "$T/bright.png" Avg)"; read -r r0 _ _ <<<"$(stat_of "$T/base.png" Avg)"
awk -v a="$r1" -v b="$r0" 'BEGIN { exit !(a > b + 5) }' && ok || bad "exposure +1.5 brightens the viewport ($r0 -> $r1)"

# Same preset + camera + size -> the same pixels as the CLI (both llvmpipe on this machine;
# 1/255 allows rounding differences between the GLX and EGL paths).
"$ET" render --preset "$T/saved.json" --size "$size" --out "$T/cli.png" >/dev/null
idiff -fail 0.004 -failpercent 0.1 "$T/bright.png" "$T/cli.png" >/dev/null && ok || bad "editor viewport == eyetooth render ($(idiff "$T/bright.png" "$T/cli.png" | tail -3 | tr '\n' ' '))"

ls -A "$T/work" | grep -q . && bad "files written to the working directory: $(ls -A "$T/work")" || ok
[[ -z "$(ls -A "$T/config")" ]] && ok || bad "--no-config wrote $(ls -R "$T/config")"

# ---- 1b. unsaved changes are never lost without asking ----------------------------------
cat > "$T/prompt.txt" <<SCRIPT
set post.exposure 1
drop $SRC/presets/reference-sphere.json
expect-prompt yes
answer cancel
expect-prompt no
expect post.exposure 1
drop $SRC/presets/reference-sphere.json
answer discard
expect-dirty no
expect post.exposure 0
set post.exposure 2
close
expect-prompt yes
answer cancel
save $T/prompt.json
close
SCRIPT
out=$(edit "$START" --no-config --script "$T/prompt.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "prompt session exited $rc: $out"
"$ET" preset show "$T/prompt.json" 2>/dev/null | grep -q '"exposure": 2.0' && ok || bad "saved before closing"

# ---- 1c. an HDR image dropped on the window sets the environment map; a PNG does not ------
# (#15 item 3: the editor accepts exactly what validation and the renderer accept)
"$ET" env export "$T/drop.exr" --width 16 >/dev/null
printf 'drop %s\nexpect env.path %s\nexpect-undo 1\nundo\nquit\n' "$T/drop.exr" "$T/drop.exr" > "$T/drop.txt"
out=$(edit "$START" --no-config --script "$T/drop.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "image drop session exited $rc: $out"
printf 'drop %s\nexpect-undo 0\nquit\n' "$T/base.png" > "$T/drop.txt"
out=$(edit "$START" --no-config --script "$T/drop.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$out" == *"base.png: env.path: environment maps must be .exr or .hdr"* ]] && ok \
  || bad "a dropped PNG must be refused as env.path: exit $rc: $out"

# ---- 2. A/B comparison and camera controls ---------------------------------------------
cat > "$T/ab.txt" <<SCRIPT
snapshot-b
view diff
screenshot $T/diff_same.png
set post.exposure 2
orbit 40 10
zoom 2
focal 85
screenshot $T/diff.png
view split
split 0.5
screenshot $T/split.png
expect-undo 4
quit
SCRIPT
out=$(edit "$START" --no-config --script "$T/ab.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "A/B session exited $rc: $out"
read -r m _ _ <<<"$(stat_of "$T/diff_same.png" Max)"
[[ "$m" == "0" ]] && ok || bad "difference of identical looks is black (max $m)"
read -r m _ _ <<<"$(stat_of "$T/diff.png" Max)"
[[ -n "$m" && "$m" -gt 20 ]] && ok || bad "difference of different looks is visible (max $m)"
# The live A/B views refine A and then B in steps (not whole in one UI frame) and compare their
# last complete frames: the difference of identical looks is black there too, also after the
# viewport had antialiased A (B is never jittered: A is rendered plain again for the views).
cat > "$T/ablive.txt" <<SCRIPT
wait-scene
wait 150
snapshot-b
view diff
wait 80
window-screenshot $T/ablive.png
quit
SCRIPT
window_face_stat ablive Max
read -r m _ _ <<<"$face_stat"
[[ "$m" == "0" ]] && ok || bad "the live difference of identical looks is black (max $m)"
[[ -s "$T/split.png" ]] && ok || bad "split screenshot"

# ---- 3. real input through ImGui (legacy io): a slider drag is one undo step; the shortcuts --
cat > "$T/input.txt" <<SCRIPT
wait-scene
drag post.exposure 40 0
expect-not post.exposure 0
expect-undo 1
key ctrl+z
expect post.exposure 0
key ctrl+shift+z
expect-not post.exposure 0
key ctrl+y
expect-undo 1
drag viewport 80 -20
expect-undo 2
expect-not camera.position $CAMPOS
key ctrl+z
expect camera.position $CAMPOS
quit
SCRIPT
out=$(edit "$START" --no-config --script "$T/input.txt" --frame-log "$T/input-frames.json" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "input session exited $rc: $out"
# The drags' moving frames drew interaction frames, and the frame log counts them apart
# (moving_frames: what the 30 fps target is measured on; app/editor/frame_log.h). Each drag
# moves over 6 frames (input_injection.cpp kDragSteps): the two drags give 10-14; 6 leaves room
# for a move the gesture's first frame takes before it draws, while none counted fails. The script
# waits for the scene first (as a person sees it before dragging): a drag while the textures
# still load draws nothing, and how many of its frames that takes is a race.
moving=$(python3 -c "import json,sys; print(sum(m.get('moving_frames', 0) for m in json.load(open(sys.argv[1]))['marks']))" "$T/input-frames.json" 2>&1)
[[ $moving =~ ^[0-9]+$ && $moving -ge 6 ]] && ok || bad "the drags drew $moving interaction frames (the frame log's moving_frames), expected 6 or more"

# ---- 3b. shader hot reload: a broken edit is reported, the last good program keeps rendering --
cp -r "$SRC/shaders" "$T/shaders"
cat > "$T/reload.txt" <<SCRIPT
screenshot $T/reload_before.png
sleep 8
expect-shader-error post_tonemap.frag:
set post.exposure 1
screenshot $T/reload_after.png
quit
SCRIPT
EYETOOTH_SHADER_DIR="$T/shaders" edit --no-config --script "$T/reload.txt" > "$T/reload.log" 2>&1 &
pid=$!
for _ in $(seq 120); do [[ -s "$T/reload_before.png" ]] && break; sleep 0.5; done
printf 'this is not glsl\n' >> "$T/shaders/post_tonemap.frag"
wait $pid; rc=$?
[[ $rc -eq 0 ]] && ok || bad "hot reload session exited $rc: $(cat "$T/reload.log")"
read -r m _ _ <<<"$(stat_of "$T/reload_after.png" StdDev 2>/dev/null)"
awk -v r="${m:-0}" 'BEGIN { exit !(r > 5) }' && ok || bad "the last good program renders after a failed reload"

# ---- 4. settings persist under XDG_CONFIG_HOME, never in the working directory --------
printf 'quit\n' > "$T/quit.txt"
timeout 180 "$ET" edit --size 1000x700 --script "$T/quit.txt" >/dev/null 2>&1 && ok || bad "plain session"
ini="$T/config/eyetooth/editor.ini"
[[ -f "$ini" ]] && grep -q '^\[Eyetooth\]\[State\]' "$ini" && grep -q '^WindowSize=1000,700$' "$ini" && ok \
  || bad "window size saved in \$XDG_CONFIG_HOME/eyetooth/editor.ini: $(cat "$ini" 2>&1)"
sed -i 's/^PanelWidth=.*/PanelWidth=500/' "$ini"  # a wider panel: the next run must keep it (and the window size)
timeout 180 "$ET" edit --script "$T/quit.txt" >/dev/null 2>&1 && ok || bad "second session"
grep -q '^WindowSize=1000,700$' "$ini" && grep -q '^PanelWidth=500$' "$ini" && ok || bad "settings survive a run: $(cat "$ini")"
ls -A "$T/work" | grep -q . && bad "files written to the working directory: $(ls -A "$T/work")" || ok

# ---- 4b. the export dialog: the turntable exporter stepped by the editor ------------------
cat > "$T/export.txt" <<SCRIPT
export $T/tt_%04d.png 3 64x48
wait-export
quit
SCRIPT
out=$(edit "$START" --no-config --script "$T/export.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "export session exited $rc: $out"
n=$(ls "$T"/tt_*.png 2>/dev/null | wc -l)
[[ $n -eq 3 ]] && ok || bad "export dialog wrote $n frames, expected 3"
ls "$T"/tt*.manifest.json >/dev/null 2>&1 && grep -q '"complete"' "$T"/tt*.manifest.json && ok || bad "export manifest"
ls -a "$T" | grep -q '\.tmp' && bad "export left temporary files" || ok

# The dialog offers what the CLI does, with its defaults: existing files are never replaced
# without asking (cancel keeps them; overwrite and resume answer for one start), a second
# output, transparency, AOV layers, the MP4.
before=$(stat -c %Y.%s "$T/tt_0001.png")
cat > "$T/export2.txt" <<SCRIPT
export $T/tt_%04d.png 3 64x48
expect-export-question yes
export-answer cancel
expect-export-question no
export $T/tt_%04d.png 3 64x48 out2=$T/tt_%04d.exr transparent=1 aovs=0 mp4=$T/tt.mp4
expect-export-question yes
export-answer overwrite
wait-export
quit
SCRIPT
sleep 1.1  # a rewrite must show in the mtime
out=$(edit "$START" --no-config --script "$T/export2.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "export parity session exited $rc: $out"
[[ $(stat -c %Y.%s "$T/tt_0001.png") != "$before" ]] && ok || bad "overwrite (after asking) rewrote the frames"
[[ -s $T/tt_0003.exr ]] && ok || bad "the second output (EXR) was written"
chans=$(iinfo -v "$T/tt_0001.exr" 2>&1 | grep -i "channel list")
[[ "$chans" == *" A"* && "$chans" != *"depth.Z"* ]] && ok || bad "EXR without AOV layers: $chans"
oiiotool "$T/tt_0001.exr" --ch A --printstats 2>&1 | grep -q "Stats Min: 0.000000" && ok || bad "transparent export has alpha 0"
[[ $(iinfo "$T/tt_0001.png") == *"4 channel"* ]] && ok || bad "transparent PNG is RGBA"
if command -v ffmpeg >/dev/null; then [[ -s $T/tt.mp4 ]] && ok || bad "the dialog encoded the MP4"; fi
ls -a "$T" | grep -q '\.tmp' && bad "export left temporary files" || ok

# Sliders drag relative to where they are grabbed: a click leaves the value, a drag moves it.
# The drag waits out ImGui's double-click time (0.3 s) after the click: with fast frames its press
# came within it, a double-click, which turns the slider into a text field (seen once in CI).
# Once the scene's textures are read (on a worker) and the warm-up interaction frame's steps
# are done, the viewport shows that frame while the first full frame refines in steps
# (app/editor/viewport.cpp), not an empty viewport: the window one frame after `wait-scene`.
cat > "$T/first.txt" <<SCRIPT
wait-scene
window-screenshot $T/first.png
quit
SCRIPT
window_face_stat first Avg
read -r r _ _ <<<"$face_stat"
awk -v r="$r" 'BEGIN { exit !(r > 80) }' && ok || bad "the viewport's first frames are empty (mean red $r of 255 on the face)"
# The resolution gate changes what the window shows.
cat > "$T/slider.txt" <<SCRIPT
set post.exposure 2
click post.exposure
expect post.exposure 2
sleep 0.5
drag post.exposure 30 0
expect-not post.exposure 2
window-screenshot $T/gate_off.png
gate on
window-screenshot $T/gate_on.png
quit
SCRIPT
out=$(edit "$START" --no-config --script "$T/slider.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "relative slider session exited $rc: $out"
cmp -s "$T/gate_off.png" "$T/gate_on.png" && bad "the resolution gate shows nothing" || ok

# ---- 4b'. the Bake button: a small Virtual Light Stage bake in the background lands in the
# cache, the scene picks its maps up (bake.use) and the UI kept drawing frames meanwhile.
cat > "$T/bake.txt" <<SCRIPT
set bake.size 32
set bake.samples 2
bake M_Face
wait-bake
expect-message baked 1 part
quit
SCRIPT
# The first bake on a GL driver warms its maps' shaders before the viewport draws them
# (bake_job.h: their float textures are variants of their own), once per stamp. Caches of its
# own, eyetooth's and Mesa's (the later sections keep theirs).
printf 'wait-scene\nset bake.size 32\nset bake.samples 2\nbake M_Face\nwait-bake\nexpect-message baked 1 part\nquit\n' > "$T/bakewarm.txt"
out=$(MESA_SHADER_CACHE_DIR="$T/mesa-bake" EYETOOTH_CACHE_DIR="$T/bakewarm" edit "$START" --no-config --script "$T/bakewarm.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && compgen -G "$T/bakewarm/programs/warm-*-bake-skin.txt" >/dev/null &&
  grep -q "warm: the look at 640x360" "$T/bakewarm/programs/warm-bake.log" &&
  python3 -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['bake']['use'] is True else 1)" "$T/bakewarm/programs/warm-bake-look.json" &&
  ok || bad "the first bake warmed no shaders for its maps ($rc): $out $(cat "$T/bakewarm/programs/warm-bake.log" 2>&1)"
rm -f "$T/bakewarm/programs/warm-bake.log"
out=$(MESA_SHADER_CACHE_DIR="$T/mesa-bake" EYETOOTH_CACHE_DIR="$T/bakewarm" edit "$START" --no-config --script "$T/bakewarm.txt" 2>&1); rc=$?
[[ $rc -eq 0 && ! -e $T/bakewarm/programs/warm-bake.log ]] && ok || bad "a second bake warmed its maps again ($rc): $out"
# Mesa's cache cleared: the bakes' stamps go with the first start's, and the next bake warms again.
rm -rf "$T/mesa-bake"
out=$(MESA_SHADER_CACHE_DIR="$T/mesa-bake" EYETOOTH_CACHE_DIR="$T/bakewarm" edit "$START" --no-config --script "$T/bakewarm.txt" 2>&1); rc=$?
[[ $rc -eq 0 && -e $T/bakewarm/programs/warm-bake.log ]] && ok || bad "a cleared Mesa cache's next bake did not warm ($rc): $out"
# (A cache of its own: no shader warm-up beside the bake, section 0 has tested it.)
out=$(EYETOOTH_CACHE_DIR="$T/bakecache" edit "$START" --no-config --no-shader-warmup --script "$T/bake.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "bake session exited $rc: $out"
[[ -n $(find "$T/bakecache/bakes" -name bake.json 2>/dev/null) ]] && ok || bad "the editor's bake wrote no bake.json"

# ---- 4c. a mesh: its parts, a shading model reassigned, picking, a mesh that cannot load -------
# A two-material OBJ (M_Face, M_Teeth; 24 units tall, so centimetres are guessed) the test writes.
python3 - "$T/two.obj" <<'PY'
import math, sys
obj = sys.argv[1]; v = []; faces = {"M_Face": [], "M_Teeth": []}
def grid(mat, n, fn):
    base = len(v)
    v.extend(fn(i / n, j / n) for j in range(n + 1) for i in range(n + 1))
    for j in range(n):
        for i in range(n):
            a = base + j * (n + 1) + i + 1
            faces[mat].append((a, a + 1, a + n + 2, a + n + 1))
grid("M_Face", 8, lambda u, w: (20 * (u - .5), 24 * (w - .5), 6 * math.cos((u - .5) * 2.5)))
grid("M_Teeth", 5, lambda u, w: (3 * math.sin((u - .5) * 2), -5 + 2 * (w - .5), 7.5 + 1.5 * math.cos((u - .5) * 2)))
open(obj[:-4] + ".mtl", "w").write("newmtl M_Face\nKd 0.8 0.6 0.5\nnewmtl M_Teeth\nKd 0.9 0.9 0.85\n")
with open(obj, "w") as o:
    o.write("mtllib two.mtl\n" + "".join("v %g %g %g\n" % p for p in v))
    for mat, fs in faces.items():
        o.write("usemtl %s\n" % mat + "".join("f %d %d %d %d\n" % q for q in fs))
PY
printf 'not a mesh\nf 1 2 3\n' > "$T/broken.obj"
cat > "$T/mesh.txt" <<SCRIPT
wait 1  # the first frame builds the scene after this action
expect-scene two.obj
expect-dirty no
expect-part M_Teeth teeth visible
part-model M_Teeth skin
expect-undo 1
expect-part M_Teeth skin
isolate M_Teeth
expect-part M_Face skin hidden
isolate M_Teeth
expect-part M_Face skin visible
expect-undo 3
save $T/mesh.json
# Picking: a plain click only with pick mode on (or Alt); a drag in pick mode still orbits.
click viewport
expect-selected none
click viewport alt
expect-selected M_Face
select M_Teeth
pick-mode on
click viewport
expect-selected M_Face
drag viewport 80 -20
expect-undo 4
frame mouth
expect-undo 5
# A missing file and a file that is not a mesh: the error in the status line, the scene kept.
open $T/missing.obj
expect-message missing.obj
expect-scene two.obj
expect-undo 5
drop $T/broken.obj
expect-message broken.obj
expect-scene two.obj
expect-part M_Teeth skin
expect-undo 5
screenshot $T/mesh.png
quit
SCRIPT
# A smaller window: llvmpipe renders the viewport once per edit, and nothing here needs its size.
out=$(timeout 180 "$ET" edit "$T/two.obj" --size 800x500 --no-config --script "$T/mesh.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "mesh session exited $rc: $out"
grep -q "opened $T/two.obj: 2 parts, 178 triangles" <<<"$out" && ok || bad "the opened mesh is reported: $out"
"$ET" preset show "$T/mesh.json" 2>/dev/null | python3 -c "
import json, sys; d = json.load(sys.stdin)
assert d['parts'] == {'M_Teeth': {'model': 'skin'}}, d.get('parts')
assert d['scene']['mesh'] == sys.argv[1], d['scene']" "$T/two.obj" && ok || bad "saved preset has the part's model and the mesh: $(cat "$T/mesh.json")"
read -r m _ _ <<<"$(stat_of "$T/mesh.png" StdDev 2>/dev/null)"
awk -v r="${m:-0}" 'BEGIN { exit !(r > 5) }' && ok || bad "the kept scene still renders after the failed loads"
# A part's texture file that is not there: read on the worker (the viewport waits with its last
# image), a checker stands in, and the Parts panel's warning names it once it has been read.
cat > "$T/texture.txt" <<SCRIPT
wait-scene
part-texture M_Face albedo $T/nowhere.png
wait 1
wait-scene
wait 1
expect-warning nowhere.png': texture not found; using a checker
quit
SCRIPT
out=$(timeout 120 "$ET" edit "$T/two.obj" --size 800x500 --no-config --script "$T/texture.txt" 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "missing-texture session exited $rc: $out"

# ---- 5. bad scripts and arguments ------------------------------------------------------
"$ET" edit --help | grep -q -- '--script' && ok || bad "edit --help"
printf 'set post.exposure 1\nfrobnicate\n' > "$T/badscript.txt"
err=$("$ET" edit --script "$T/badscript.txt" 2>&1); rc=$?
[[ $rc -eq 2 && "$err" == *"badscript.txt:2: unknown action 'frobnicate'"* ]] && ok || bad "bad script: $rc $err"
printf 'set post.exposur 1\n' > "$T/badparam.txt"
# The program record the sessions above left (their frames' programs, prebuilt at the next start):
# a session that fails before its first frame must not replace it with nothing.
rec="$T/cache/programs/editor.txt"
[[ -s $rec ]] && ok || bad "the sessions left no program record in their cache"
cp "$rec" "$T/record_before" 2>/dev/null
err=$(edit --no-config --script "$T/badparam.txt" 2>&1); rc=$?
[[ $rc -eq 1 && "$err" == *"did you mean 'post.exposure'"* ]] && ok || bad "bad parameter in script: $rc $err"
cmp -s "$rec" "$T/record_before" && ok || bad "a session that drew no frame replaced the program record ($(wc -c < "$rec") bytes)"
err=$("$ET" edit "$T/bad.json" 2>&1); rc=$?
[[ $rc -eq 2 && "$err" == *"camera.fov"* ]] && ok || bad "bad preset on the command line: $rc $err"

finish
