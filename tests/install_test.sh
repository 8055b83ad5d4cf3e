#!/usr/bin/env bash
# The install target (issue 13): install into a temporary prefix, move the installed tree somewhere
# else, and run `kicklab kick` from there. The binary finds its URDF, meshes and skill beside itself
# (<prefix>/bin/../share/kicklab) before the source tree it was built from; to show that the source
# tree is not what it read, the moved copy's skill is then broken and the run must fail naming it.
# $KICKLAB_DATA_DIR comes before both: with it pointing at a good copy, the broken install runs.
# usage: install_test.sh CMAKE BUILD_DIR SOURCE_DIR
set -euo pipefail
CMAKE=$1 BUILD=$2 SOURCE=$3
T=$(mktemp -d /tmp/kicklab_install.XXXXXX)
trap 'rm -rf "$T"' EXIT
"$CMAKE" --install "$BUILD" --prefix "$T/prefix" > "$T/install.log"
for f in bin/kicklab share/kicklab/robot_models/nao_type4.urdf share/kicklab/robot_models/skills/ut.skl \
         share/kicklab/robot_models/meshes/unit_box.obj include/kicklab/core/data_path.h \
         include/kicklab/learning/protocols/kick_mdp.h; do
  [ -e "$T/prefix/$f" ] || { echo "install_test: $f was not installed"; exit 1; }
done
mv "$T/prefix" "$T/moved"
K="$T/moved/bin/kicklab"
args="kick --trials 2 --seed 3 --jobs 1 --json"
# the same kicks as the build tree's binary
"$K" $args > "$T/installed.json"
"$BUILD/tools/kicklab" $args > "$T/built.json"
cmp "$T/installed.json" "$T/built.json" || { echo "install_test: installed kick differs"; exit 1; }
# it read the moved copy: a broken skill there is what it reports
echo "this is not a skill" > "$T/moved/share/kicklab/robot_models/skills/ut.skl"
if "$K" $args > /dev/null 2> "$T/err.txt"; then echo "install_test: ran with a broken skill"; exit 1; fi
grep -q "$T/moved/share/kicklab/robot_models/skills/ut.skl" "$T/err.txt" ||
  { echo "install_test: the error does not name the installed skill:"; cat "$T/err.txt"; exit 1; }
# $KICKLAB_DATA_DIR comes first
mkdir -p "$T/data/robot_models"
cp -r "$SOURCE/robot_models/skills" "$T/data/robot_models/"
KICKLAB_DATA_DIR="$T/data" "$K" $args > "$T/env.json"
cmp "$T/env.json" "$T/built.json" || { echo "install_test: KICKLAB_DATA_DIR's skill was not used"; exit 1; }
echo "install_test: ok"
