#!/usr/bin/env bash
# Regenerates docs/images/editor.png: the editor on the default head under Xvfb, the Scene tab
# with a part selected (its outline in the viewport) and the mouth's blendshapes. Look at the result before committing it.
#   bash tests/editor/docs_screenshot.sh build/app/eyetooth [OUT.png]
set -eu
ET=$(realpath "$1"); SRC=$(cd "$(dirname "$0")/../.." && pwd)
OUT=$(realpath -m "${2:-$SRC/docs/images/editor.png}")
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cat > "$T/shot.txt" <<SCRIPT
wait 2
frame face
pick-mode on
click viewport
expect-selected M_Face
select M_Teeth
blendshape mouthSmile_L 0.9
blendshape mouthSmile_R 0.9
blendshape-filter mouth
sleep 1
window-screenshot $OUT
quit
SCRIPT
cd "$T"
xvfb-run -a -s "-screen 0 1280x1000x24" "$ET" edit --size 1280x1000 --no-config --script "$T/shot.txt"
echo "wrote $OUT"
