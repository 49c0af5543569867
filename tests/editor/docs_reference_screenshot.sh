#!/usr/bin/env bash
# Regenerates docs/images/editor_reference.png: the editor's viewport on the default head in the
# A | B split, raster A against the physical path-traced reference (B) at 64 spp, half the
# viewport's pixels. Takes a minute or two on two cores. Look at the result before committing it.
#   bash tests/editor/docs_reference_screenshot.sh build/app/eyetooth [OUT.png]
set -eu
ET=$(realpath "$1"); SRC=$(cd "$(dirname "$0")/../.." && pwd)
OUT=$(realpath -m "${2:-$SRC/docs/images/editor_reference.png}")
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cat > "$T/shot.txt" <<SCRIPT
wait 2
reference-spp 64
reference on
split 0.5
wait-reference 64
screenshot $OUT
quit
SCRIPT
cd "$T"
xvfb-run -a -s "-screen 0 1280x800x24" "$ET" edit "$SRC/presets/default.json" --size 1280x800 --no-config --script "$T/shot.txt"
echo "wrote $OUT"
