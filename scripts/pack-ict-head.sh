#!/usr/bin/env bash
# Packs the ICT-FaceKit generic neutral head (USC ICT, MIT licence) and its 17 expressions
# into the project's own asset: assets/ict-facekit/ict-head.glb (12 parts, the expressions as
# sparse morph targets), with its LICENSE and a README saying what it holds and how it was
# made. The product reads only assets/; the source folder is read here, once.
#   bash scripts/pack-ict-head.sh [SOURCE_DIR]   (default ../shared/assets/ict-facekit)
set -euo pipefail
cd "$(dirname "$0")/.."
src="${1:-../shared/assets/ict-facekit}"
out=assets/ict-facekit
bin=build/app/eyetooth
for f in "$src/generic_neutral_mesh.obj" "$src/ICTFaceModelMaterial.mtl" "$src/LICENSE"; do
  [[ -f $f ]] || { echo "pack-ict-head: missing $f" >&2; exit 1; }
done
[[ -d $src/expressions ]] || { echo "pack-ict-head: missing $src/expressions" >&2; exit 1; }

# Build (make decides what is out of date).
[[ -f build/CMakeCache.txt ]] || cmake -S . -B build >/dev/null
cmake --build build --target eyetooth -j"$(nproc)" >/dev/null

mkdir -p "$out"
# The source is in centimetres; say so instead of relying on the size guess.
"$bin" mesh convert "$src/generic_neutral_mesh.obj" --blendshapes "$src/expressions" --units cm \
  --out "$out/ict-head.glb"
install -m 644 "$src/LICENSE" "$out/LICENSE"

info=$("$bin" mesh info "$out/ict-head.glb" | grep -v '^load time')
sources=$(cd "$src" && sha256sum generic_neutral_mesh.obj ICTFaceModelMaterial.mtl expressions/*.obj.xz)
size=$(stat -c %s "$out/ict-head.glb")
cat > "$out/README.md" <<README
# ICT-FaceKit generic neutral head

\`ict-head.glb\` is the generic neutral face of **ICT-FaceKit** (USC Institute for Creative
Technologies, <https://github.com/ICT-VGL/ICT-FaceKit>), © 2020 USC ICT, released under the
MIT licence: see [LICENSE](LICENSE), copied unchanged from the source. Face, back of the head,
mouth socket with gums and tongue, teeth, eyeballs (sclera and iris), lacrimal fluid, eye blend,
eye occlusion and eyelash shells, with 17 of the FaceKit's expressions as blendshapes.

## How it was made

\`bash scripts/pack-ict-head.sh\` ran

    eyetooth mesh convert generic_neutral_mesh.obj --blendshapes expressions --units cm --out ict-head.glb

on the FaceKit's \`generic_neutral_mesh.obj\` + \`ICTFaceModelMaterial.mtl\` (centimetres, +y up,
face towards +z, mostly quads, no normals) and \`expressions/*.obj.xz\` (same topology). The
converter (render/core/mesh_import.h, docs/HEADS.md) splits the mesh into one part per material,
triangulates, computes angle-weighted normals (welded across UV seams) and stores positions in
metres as glTF requires. Each expression is a morph target holding only the vertices it moves
(more than 1e-6 of the head's size) and the neighbours whose normals change: sparse accessors,
no quantization. $size bytes.

Sources (sha256):

\`\`\`
$sources
\`\`\`

## Contents (\`eyetooth mesh info\`)

\`\`\`
$info
\`\`\`
README
echo "pack-ict-head: wrote $out/ict-head.glb ($size bytes), $out/LICENSE, $out/README.md"
