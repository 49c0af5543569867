#!/usr/bin/env bash
# eyetooth bench runs at a tiny size and its --json output is valid JSON with the fields
# issue 14 names at each size (values are not checked: timings vary by machine and load).
set -uo pipefail
ET="$1"; SRC="$2"
source "$SRC/tests/cli/lib.sh"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export EYETOOTH_CACHE_DIR="$tmp/cache"

if "$ET" bench --sizes 64x36,96x54 --frames 1 --json --set shadow.resolution=256 >"$tmp/bench.json" 2>"$tmp/err"; then ok
else bad "bench failed: $(cat "$tmp/err")"; fi
if python3 - "$tmp/bench.json" <<'PY'; then ok; else bad "bench JSON lacks fields: $(head -c 400 "$tmp/bench.json")"; fi
import json, sys
j = json.load(open(sys.argv[1]))
sizes = j["sizes"]
assert [(s["width"], s["height"]) for s in sizes] == [(64, 36), (96, 54)], sizes
for s in sizes:
    for k in ["passes_ms", "full_ms", "baseline_ms", "full_over_baseline", "interactive_ms", "still_total_ms",
              "export_over_render"]:
        assert k in s, k
    for p in ["shadow", "shadow_mask", "surface", "background", "ao", "blur", "composite", "tonemap", "readback"]:
        assert p in s["passes_ms"] and s["passes_ms"][p] >= 0, p
    assert s["still_total_ms"] > 0 and s["full_ms"] > 0 and s["baseline_ms"] > 0
    # The surface pass by material shader adds up to the clocked surface pass.
    by = s["surface_by_shader_ms"]
    assert {"skin", "eye", "teeth"} <= set(by), by
    assert abs(sum(by.values()) - s["passes_wall_ms"]["surface"]) < 1e-6 * max(1.0, s["passes_wall_ms"]["surface"]), by
    assert 1 <= s["interactive_divisor"] <= 6, s["interactive_divisor"]
for k in ["environment_prefilter_ms", "texture_generation_ms", "mesh"]:
    assert k in j, k
assert j["bake"]["rays"] > 0 and j["bake"]["rays_per_second"] > 0, j["bake"]  # the offline renderer's speed
PY
# --frame-only: the frame's numbers and nothing else (no stills, turntables or one-off costs).
if "$ET" bench --sizes 64x36 --frames 1 --frame-only --json --set shadow.resolution=256 >"$tmp/frame.json" 2>"$tmp/err"; then ok
else bad "bench --frame-only failed: $(cat "$tmp/err")"; fi
if python3 - "$tmp/frame.json" <<'PY'; then ok; else bad "bench --frame-only JSON: $(head -c 400 "$tmp/frame.json")"; fi
import json, sys
j = json.load(open(sys.argv[1]))
assert j["frame_only"] is True
s = j["sizes"][0]
for k in ["passes_ms", "passes_wall_ms", "surface_by_shader_ms", "full_ms", "baseline_ms", "interactive_ms"]:
    assert k in s, k
assert "still_total_ms" not in s and "export_over_render" not in s, s
assert "mesh" not in j and "bake" not in j, list(j)
PY
"$ET" bench --sizes 64x36 --frames 1 >"$tmp/table.txt" 2>&1 && grep -q "full / baseline" "$tmp/table.txt" && ok || bad "bench table: $(cat "$tmp/table.txt")"
expect_fail 2 "sizes" -- bench --sizes 64x
expect_fail 2 "supersample" -- render --supersample 5
echo "bench: $passes passed, $fails failed"
[[ $fails -eq 0 ]]
