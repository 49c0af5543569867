#!/usr/bin/env bash
# The fidelity of the real-time look against the path-traced reference (docs/REFERENCE_RENDER.md):
# for each view, the raster's full look, the raster's Lambert + Blinn-Phong baseline (the spec's
# approximations off), and the path tracer's physical reference; then `eyetooth compare` of each
# against the reference, summed into eyes (sclera, iris, cornea) and mouth (teeth, gums, tongue),
# over the regions of the real-time image's material layer. "physical" is the full look with
# shading.light_specular = physical.
# Writes OUT/fidelity.json and prints a table.
# usage: scripts/measure-fidelity.sh [OUT_DIR] [SPP]     (default out/fidelity, 256)
set -euo pipefail
cd "$(dirname "$0")/.."
ET=${ET:-build/app/eyetooth}
OUT=${1:-out/fidelity}
SPP=${2:-256}
SIZE=${SIZE:-640x360}
VIEWS=${VIEWS:-"face eye_right mouth"}
mkdir -p "$OUT"
# The baseline: the same scene, lights, shadows, environment and corneal refraction, with Lambert
# on the geometry normals instead of the soft terminator, hybrid normals and scatter blends, no
# iris darkening or caustic normal, no SSAO.
BASELINE=(--set shading.diffuse_model=lambert --set bake.use=false --set sclera.scatter_blend=0
          --set teeth.scatter_blend=0 --set gums.scatter_blend=0 --set tongue.scatter_blend=0
          --set iris.caustic_blend=0 --set "iris.darkening=0 1;1 1" --set ao.enabled=false)
for v in $VIEWS; do
  [[ -f $OUT/ref_$v.exr ]] || "$ET" render --engine path --spp "$SPP" --size "$SIZE" --view "$v" --out "$OUT/ref_$v.exr"
  "$ET" render --size "$SIZE" --view "$v" --out "$OUT/raster_$v.exr" > /dev/null
  "$ET" render --size "$SIZE" --view "$v" --set shading.light_specular=physical --out "$OUT/physical_$v.exr" > /dev/null
  "$ET" render --size "$SIZE" --view "$v" "${BASELINE[@]}" --out "$OUT/baseline_$v.exr" > /dev/null
  for kind in raster physical baseline; do
    "$ET" compare "$OUT/${kind}_$v.exr" "$OUT/ref_$v.exr" --json > "$OUT/${kind}_$v.json"
    "$ET" compare "$OUT/${kind}_$v.exr" "$OUT/ref_$v.exr" --diff "$OUT/diff_${kind}_$v.png" > /dev/null
  done
done
python3 - "$OUT" $VIEWS <<'PY'
import json, math, sys
out, views = sys.argv[1], sys.argv[2:]
groups = {"eyes": ["sclera", "iris", "cornea"], "mouth": ["teeth", "gums", "tongue"], "skin": ["skin"],
          "foreground": ["foreground"]}
result = {}
print(f"{'view':10} {'region':10} {'pixels':>7} | {'MAE full':>9} {'phys.spec':>9} {'baseline':>9} {'gain':>6} | {'RMSE full':>9} {'baseline':>9} | {'SSIM full':>9} {'baseline':>9}")
for v in views:
    result[v] = {}
    data = {k: json.load(open(f"{out}/{k}_{v}.json"))["regions"] for k in ("raster", "physical", "baseline")}
    for g, names in groups.items():
        row = {}
        for k in ("raster", "physical", "baseline"):
            regs = [data[k][n] for n in names if n in data[k] and data[k][n]["pixels"] > 0]
            n = sum(r["pixels"] for r in regs)
            if n == 0:
                continue
            row[k] = {"pixels": n,
                      "mae": sum(r["pixels"] * r["mae"] for r in regs) / n,
                      "rmse": math.sqrt(sum(r["pixels"] * r["rmse"] ** 2 for r in regs) / n),
                      "ssim": sum(r["pixels"] * r["ssim"] for r in regs) / n}
        if "raster" not in row:
            continue
        gain = 1.0 - row["raster"]["mae"] / row["baseline"]["mae"] if row["baseline"]["mae"] > 0 else 0.0
        row["mae_reduction"] = gain
        result[v][g] = row
        r, ph, b = row["raster"], row["physical"], row["baseline"]
        print(f"{v:10} {g:10} {r['pixels']:7d} | {r['mae']:9.4f} {ph['mae']:9.4f} {b['mae']:9.4f} {gain*100:5.0f}% | {r['rmse']:9.4f} {b['rmse']:9.4f} | {r['ssim']:9.4f} {b['ssim']:9.4f}")
json.dump(result, open(f"{out}/fidelity.json", "w"), indent=2)
PY
