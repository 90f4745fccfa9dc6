#!/usr/bin/env bash
# Runs docs/worked-example.md as written: every ```sh block, in order, in an empty folder
# holding `scans/` (the cylinder test set converted to metres with Z up, as a lab would deliver
# it) and the step-2 file for those shapes; `mensura my-set` runs under xvfb-run with a window
# screenshot and --quit. Also checks the page's claim that unconverted scans are refused.
# Usage: worked-example-test.sh MENSURA_CLI MENSURA SOURCE_DIR
set -euo pipefail
cli=$1 gui=$2 src=$3
work=$(mktemp -d /tmp/mensura-worked-example.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/bin" "$work/home"
ln -s "$cli" "$work/bin/mensura-cli"
ln -s "$gui" "$work/bin/mensura"
export PATH=$work/bin:$PATH HOME=$work/home XDG_CONFIG_HOME=$work/home/.config \
  XDG_CACHE_HOME=$work/home/.cache
cd "$work"

# The lab's scans: metres, Z up, facing -Y.
mkdir scans
set_dir=$src/tests/data/sets/cylinders
for mesh in "$set_dir"/subjects/*; do
  name=$(basename "${mesh%.*}")
  mensura-cli convert --in "$mesh" --out "scans/$name.obj" --units m --up z --quiet
done
# Before step 1: the same scans declared as millimetres are refused, saying they look like metres.
mkdir -p unconverted/subjects
cp scans/*.obj unconverted/subjects/
cp scans/c1.obj unconverted/template.obj
sed 's/"normal": \[0, 1, 0\]/"normal": [0, 0, 1]/' "$set_dir/measurements.json" >measurements-z.json
cp measurements-z.json unconverted/measurements.json
python3 - <<'PY'
import json, pathlib
subjects = [{"id": p.stem, "mesh": f"subjects/{p.name}"} for p in sorted(pathlib.Path("unconverted/subjects").glob("*.obj"))]
json.dump({"format": "mensura-training-set", "version": 1, "name": "unconverted", "units": "mm",
           "up": "z", "front": "-y", "template": "template.obj", "measurements": "measurements.json",
           "subjects": subjects}, open("unconverted/manifest.json", "w"))
PY
if mensura-cli train --set unconverted --out x.mensura-model --quiet 2>refusal.txt; then
  echo "FAILED: a set in metres declared as mm was trained"; exit 1
fi
grep -q "The meshes look like metres" refusal.txt || { cat refusal.txt; echo "FAILED: no unit advice"; exit 1; }
cat refusal.txt

# The page's shell blocks, in order; step 2's file is ours (the page's example is for a body).
awk '/^```sh$/{on=1; n++; print "# --- block " n; next} /^```$/{on=0} on' \
  "$src/docs/worked-example.md" >blocks.sh
grep -qx 'mensura my-set' blocks.sh || { echo "FAILED: the page no longer opens the designer"; exit 1; }
sed -i "s|^mensura my-set\$|xvfb-run -a -s '-screen 0 1280x800x24' mensura my-set --window-screenshot $work/designer.png --quit|" blocks.sh
printf '{"units": "mm", "values": {"stature": 1150}}\n' >targets.json
# After block 1 (the conversion) the measurements file is in place.
awk -v file="$work/measurements-z.json" '/^# --- block 2$/{print "cp " file " my-set/measurements.json"} {print}' \
  blocks.sh >run.sh
bash -euxo pipefail run.sh
file designer.png | grep -q 'PNG image' || { echo "FAILED: the designer showed nothing"; exit 1; }
[ -s body.obj ] && grep -q '^# units: m$' body.obj && grep -q '^# up: +z$' body.obj ||
  { echo "FAILED: body.obj is not in metres with Z up"; exit 1; }
echo "worked example: every command ran"
