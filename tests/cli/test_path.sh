#!/usr/bin/env bash
# `eyetooth render --engine path` as a user runs it: the default head traced into an EXR with the
# beauty and the normal/depth/material layers, a PNG, the same seed giving the same file and
# another seed another, the spec BRDF mode, and bad input (exit code 2, one line).
# usage: test_path.sh EYETOOTH SOURCE_DIR
ET="$1"; SRC="$2"
source "$SRC/tests/cli/lib.sh"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export EYETOOTH_CACHE_DIR="$tmp/cache"

small=(--size 48x32 --spp 2 --quiet)
if "$ET" render --engine path "${small[@]}" --out "$tmp/a.exr" > "$tmp/out.txt" 2>&1 &&
   grep -q "path traced, 2 spp" "$tmp/out.txt"; then ok; else bad "path render: $(cat "$tmp/out.txt")"; fi
chans=$(iinfo -v "$tmp/a.exr" 2>/dev/null | grep -i "channel list" || true)
for c in R G B A normal.X depth.Z material.R; do
  if grep -q "$c" <<<"$chans"; then ok; else bad "a.exr lacks channel $c ($chans)"; fi
done
# The head covers the middle of the frame: material ids there are not 0 (oiiotool's stats of the layer).
if oiiotool "$tmp/a.exr" --ch material.R --printinfo:stats=1 2>/dev/null | grep -q "Stats Max: [1-9]"; then ok
else bad "material layer is empty: $(oiiotool "$tmp/a.exr" --ch material.R --printinfo:stats=1 2>&1 | grep Stats)"; fi
"$ET" render --engine path "${small[@]}" --out "$tmp/b.exr" > /dev/null 2>&1
if cmp -s "$tmp/a.exr" "$tmp/b.exr"; then ok; else bad "the same seed gave different files"; fi
"$ET" render --engine path "${small[@]}" --seed 7 --out "$tmp/c.exr" > /dev/null 2>&1
if ! cmp -s "$tmp/a.exr" "$tmp/c.exr"; then ok; else bad "another seed gave the same file"; fi
if "$ET" render --engine path "${small[@]}" --brdf spec --threads 1 --out "$tmp/s.png" > /dev/null 2>&1 && [[ -s $tmp/s.png ]]; then ok
else bad "spec mode PNG"; fi

expect_fail 2 "engine 'gpu'" -- render --engine gpu --out "$tmp/x.png"
expect_fail 2 "brdf 'pbr'" -- render --engine path --brdf pbr --out "$tmp/x.png"
expect_fail 2 "spp '0'" -- render --engine path --spp 0 --out "$tmp/x.png"
expect_fail 2 "needs --engine path" -- render --spp 4 --out "$tmp/x.png"
expect_fail 2 "supersample is for the raster" -- render --engine path --supersample 2 --out "$tmp/x.png"
[[ ! -e $tmp/x.png ]] && ok || bad "a refused render wrote a file"

# SIGINT during a long render exits 130 and writes nothing.
"$ET" render --engine path --size 320x180 --spp 4096 --quiet --out "$tmp/long.exr" > /dev/null 2>&1 &
# (A background job starts with SIGINT ignored until the program installs its handler: send it
# until the process is gone.)
pid=$!; sleep 2
for _ in $(seq 30); do kill -INT $pid 2>/dev/null || break; sleep 1; done
wait $pid; rc=$?
if [[ $rc -eq 130 && ! -e $tmp/long.exr ]]; then ok; else bad "interrupted path render: exit $rc"; fi

echo "path: $passes passed, $fails failed"
exit $((fails > 0))
