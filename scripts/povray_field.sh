#!/usr/bin/env bash
# A camera field rendered by another ray tracer (POV-Ray), its disparities from `rayset mvs`,
# and `rayset field eval` on its held-out views: the ordering of the camera-field methods on
# images rayset did not make (reflections, glass, area-light shadows, antialiasing).
#
#   scripts/povray_field.sh [OUT] [COLSxROWS] [WxH] [FOCAL_PX] [SPACING]
#
# OUT/field: the grid's images and transforms.json (no `rayset` block: the surface and grid
# are inferred), OUT/heldout: the cell centres' images and transforms.json, OUT/mvs: the field
# with disparities, OUT/table.txt: the evaluation, OUT/eval: its side-by-side pictures.
set -euo pipefail

out=${1:-povray-out}
grid=${2:-4x4}
size=${3:-640x480}
focal=${4:-560}
spacing=${5:-0.12}
cols=${grid%x*} rows=${grid#*x} width=${size%x*} height=${size#*x}
here=$(cd "$(dirname "$0")/.." && pwd)
rayset=${RAYSET:-$here/build/rayset}
scene=$here/data/povray/field_scene.pov

command -v povray >/dev/null || { echo "povray_field.sh: povray is not installed (apt-get install povray)" >&2; exit 2; }
[[ -x $rayset ]] || { echo "povray_field.sh: $rayset not built (make build)" >&2; exit 2; }
[[ -e $out ]] && { echo "povray_field.sh: $out exists; name a new folder" >&2; exit 2; }
mkdir -p "$out/field" "$out/heldout"

# Renders grid coordinates (u, v) — column and row, fractional between grid points — to
# DIR/NAME.png and prints its transforms.json frame. POV (x, y, z) is rayset (x, -y, z).
render() {
  local dir=$1 name=$2 u=$3 v=$4
  local x y
  x=$(awk -v u="$u" -v s="$spacing" -v c="$cols" 'BEGIN { printf "%.6f", (u - (c - 1) / 2) * s }')
  y=$(awk -v v="$v" -v s="$spacing" -v r="$rows" 'BEGIN { printf "%.6f", ((r - 1) / 2 - v) * s }')
  povray +I"$scene" +O"$dir/$name.png" +W"$width" +H"$height" +FN -D +A0.2 +AM2 +R2 \
    Declare=CAM_X="$x" Declare=CAM_Y="$y" Declare=WIDTH="$width" Declare=HEIGHT="$height" \
    Declare=FOCAL="$focal" >/dev/null 2>"$dir/$name.log" ||
    { echo "povray_field.sh: povray failed on $name (see $dir/$name.log)" >&2; exit 1; }
  rm -f "$dir/$name.log"
  printf '    {"file_path": "%s.png", "transform_matrix": [[1, 0, 0, %s], [0, -1, 0, %s], [0, 0, -1, 0], [0, 0, 0, 1]]}' \
    "$name" "$x" "$(awk -v y="$y" 'BEGIN { printf "%.6f", -y }')"
}

# Writes DIR/transforms.json from frames given on stdin, one per line.
write_transforms() {
  local dir=$1
  {
    printf '{"w": %d, "h": %d, "fl_x": %s, "fl_y": %s, "cx": %s, "cy": %s, "camera_model": "PINHOLE",\n "frames": [\n' \
      "$width" "$height" "$focal" "$focal" "$(awk -v w="$width" 'BEGIN { print w / 2 }')" \
      "$(awk -v h="$height" 'BEGIN { print h / 2 }')"
    paste -sd, - | sed 's/}},    /}},\n    /g'
    printf '\n]}\n'
  } >"$dir/transforms.json"
}

total=$((cols * rows + (cols - 1) * (rows - 1))) done=0
progress() { done=$((done + 1)); printf '\rpovray_field.sh: rendered %d of %d views' "$done" "$total" >&2; }
frames=$(mktemp)
trap 'rm -f "$frames"' EXIT
for ((r = 0; r < rows; ++r)); do
  for ((c = 0; c < cols; ++c)); do
    render "$out/field" "$(printf '%04d' $((r * cols + c)))" "$c" "$r"
    echo
    progress
  done
done >"$frames"
write_transforms "$out/field" <"$frames"
for ((r = 0; r < rows - 1; ++r)); do
  for ((c = 0; c < cols - 1; ++c)); do
    render "$out/heldout" "$(printf '%04d' $((r * (cols - 1) + c)))" "$c.5" "$r.5"
    echo
    progress
  done
done >"$frames"
write_transforms "$out/heldout" <"$frames"
echo >&2

"$rayset" field info "$out/field/transforms.json"
"$rayset" mvs "$out/field/transforms.json" -o "$out/mvs" --max-disp 31
"$rayset" field eval "$out/mvs/transforms.json" "$out/heldout/transforms.json" -o "$out/eval" \
  >"$out/table.txt"
cat "$out/table.txt"
