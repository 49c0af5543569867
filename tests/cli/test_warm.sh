#!/usr/bin/env bash
# `eyetooth warm` (app/cmd_warm.cpp): it compiles the shader variants a look's frames need into
# Mesa's disk cache, so that frames drawn after it compile (almost) nothing of their own. Mesa
# stores one file per compiled shader and variant (MESA_SHADER_CACHE_DIR), so the test counts
# what a render adds to the cache after a warm: without the warm the interaction frame alone adds
# ~20 files and the look's ~50; after it, at most a few (readback conversions). (This counts
# files: Mesa 22.3's default cache layout, one file an entry.) Also: it writes nothing else, it
# warms only the renderer it is told to, it ends with its parent, and its errors are one line.
# usage: test_warm.sh EYETOOTH SOURCE_DIR
set -u
ET="$1"; SRC="$2"
source "$SRC/tests/cli/lib.sh"
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
mkdir -p "$T/work"
cd "$T/work"
export EYETOOTH_CACHE_DIR="$T/cache" MESA_SHADER_CACHE_DIR="$T/mesa"
entries() { find "$T/mesa" -type f 2>/dev/null | wc -l; }

out=$("$ET" warm -s 320x180 --verbose 2>&1); rc=$?
[[ $rc -eq 0 ]] && ok || bad "warm exited $rc: $out"
grep -q "warm: the look at 320x180" <<<"$out" && grep -q "warm: interaction frame 160x90" <<<"$out" &&
  grep -q "warm: interaction frame 53x30" <<<"$out" && ok || bad "warm --verbose names its frames: $out"
[[ -z $(ls -A "$T/work") ]] && ok || bad "warm wrote files into the working folder: $(ls -A "$T/work")"
# --program-record: the keys of the programs its frames built, one a line (the editor builds them
# ahead of its first frame on a first start), the surface's and the shadow maps' among them.
MESA_SHADER_CACHE_DIR="$T/mesa-record" "$ET" warm -s 64x36 --program-record "$T/programs.txt" >/dev/null 2>&1 ||
  bad "warm --program-record failed"
if [[ -f $T/programs.txt ]]; then
  lines=$(wc -l < "$T/programs.txt")
  [[ $lines -ge 8 ]] && grep -q '^surface.vert|skin.frag' "$T/programs.txt" &&
    grep -q '^shadow_caster.vert|' "$T/programs.txt" && ! grep -qv '^[a-z_]*\.vert|[a-z_]*\.frag' "$T/programs.txt" &&
    ok || bad "warm --program-record wrote $lines lines: $(head -3 "$T/programs.txt")"
else bad "warm --program-record wrote no file"; fi
warmed=$(entries)
[[ $warmed -ge 20 ]] && ok || bad "warm left $warmed entries in Mesa's cache"

# The look at the size warmed and its interaction frame (interactionLook: render/core/interaction.h)
# at the editor's first divisor (2), as the editor draws them.
"$ET" render -s 320x180 -o "$T/full.png" >/dev/null 2>&1 || bad "render failed"
"$ET" render -s 160x90 --set shading.texture_anisotropy=1 --set shadow.quality=fast \
  --set shadow.skin_resolution=full -o "$T/moving.png" >/dev/null 2>&1 || bad "interaction render failed"
after=$(entries)
[[ $((after - warmed)) -le 4 ]] && ok || bad "renders after warm compiled $((after - warmed)) new variants (at most 4)"

# Only the look's frames: its interaction frames compile later, in the render.
rm -rf "$T/mesa"
"$ET" warm -s 320x180 --frames full >/dev/null 2>&1 || bad "warm --frames full failed"
full=$(entries)
"$ET" render -s 160x90 --set shading.texture_anisotropy=1 --set shadow.quality=fast \
  --set shadow.skin_resolution=full -o "$T/moving.png" >/dev/null 2>&1 || bad "interaction render failed"
[[ $(($(entries) - full)) -ge 10 ]] && ok || bad "an interaction frame after warm --frames full compiled only $(($(entries) - full))"

# The editor's children: on the editor's own renderer only, and they end with it.
expect_fail 1 "warm: the GL renderer is '.*', not 'Imaginary GPU'" -- warm -s 32x18 --renderer "Imaginary GPU"
# The child compiles into an empty cache of its own (seconds of work): alive when its parent
# dies, then ended within 3 s (gone, or a zombie this machine's init has not reaped yet).
running() { local st; st=$(sed -n 's/^State:\s*\(.\).*/\1/p' "/proc/$1/status" 2>/dev/null); [[ -n $st && $st != Z ]]; }
rm -f "$T/warm.pid"
{ MESA_SHADER_CACHE_DIR="$T/mesa-parent" bash -c '"$0" warm --parent $$ -s 320x180 >/dev/null 2>&1 & echo $! > "$1"
  sleep 1; kill -9 $$' "$ET" "$T/warm.pid"; } 2>/dev/null &
for _ in $(seq 50); do [[ -s $T/warm.pid ]] && break; sleep 0.02; done
pid=$(cat "$T/warm.pid")
alive_before=0; running "$pid" && alive_before=1
wait
for _ in $(seq 30); do running "$pid" || break; sleep 0.1; done
if running "$pid"; then bad "warm --parent outlived its parent"; kill "$pid"
elif [[ $alive_before != 1 ]]; then bad "warm --parent ended before its parent was killed (the test proves nothing)"
else ok; fi
expect_fail 2 "warm: --parent 'x'" -- warm --parent x

expect_fail 2 "warm: --frames 'most': expected all, full or interaction" -- warm --frames most
expect_fail 2 "warm: size '0x10'" -- warm -s 0x10
expect_fail 2 "no.such.json" -- warm -p "$T/no.such.json"
echo "warm: $passes passed, $fails failed"
[[ $fails -eq 0 ]]
