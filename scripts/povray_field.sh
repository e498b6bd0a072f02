#!/usr/bin/env bash
# A camera field rendered by another ray tracer (POV-Ray) from any POV-Ray scene, its
# disparities from `rayset mvs`, and `rayset field eval` on its held-out views: the ordering of
# the camera-field methods on images rayset did not make (reflections, glass, area-light
# shadows, antialiasing).
#
#   scripts/povray_field.sh OUT [--scene FILE.pov] [--grid COLSxROWS] [--size WxH]
#       [--focal PX | --angle DEG] [--spacing S | --disparity PX] [--eye X,Y,Z] [--look-at X,Y,Z]
#       [--heldout centres|all] [--max-disp N] [--render-only]
#
# The scene is #included and its camera replaced by one exact pinhole camera per view (the
# last camera of a POV-Ray scene is the one used). The field lies in the plane through --eye
# perpendicular to the viewing direction eye → look-at (POV-Ray coordinates; image up is the
# scene's +y), centred on the eye, with the grid points --spacing apart, or as far apart as
# gives a neighbour disparity of --disparity pixels at the look-at point. --angle is the
# horizontal field of view, as a POV-Ray camera's `angle`. Defaults: the project's scene
# data/povray/field_scene.pov, 4x4, 640x480, focal 560 px, spacing 0.12, eye 0,0,0, look-at
# 0,0,1, held-out views at the cell centres, `rayset mvs` with the disparity range from the
# data (--max-disp auto).
#
# --heldout all adds, to the cell centres, the midpoints of the border edges between
# neighbouring grid points and a point a quarter and three quarters into the first and last
# cells: views on the field's border and off the cells' centres.
#
# OUT/field: the grid's images and transforms.json (no `rayset` block: the surface and grid
# are inferred), OUT/heldout: the held-out images and transforms.json, OUT/mvs: the field with
# disparities, OUT/table.txt: the evaluation, OUT/eval: its side-by-side pictures. With
# --render-only only OUT/field and OUT/heldout.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
rayset=${RAYSET:-$here/build/rayset}
usage() { echo "povray_field.sh: $1 (see the comment at the top of scripts/povray_field.sh)" >&2; exit 2; }

out=${1:-}
[[ -n $out && $out != --* ]] || usage "name an output folder first"
shift
scene=$here/data/povray/field_scene.pov grid=4x4 size=640x480 focal=560 angle= spacing=0.12
disparity= eye=0,0,0 look_at=0,0,1 heldout=centres max_disp=auto render_only=0
while (($#)); do
  case $1 in
    --scene | --grid | --size | --focal | --angle | --spacing | --disparity | --eye | --look-at | \
      --heldout | --max-disp)
      (($# >= 2)) || usage "$1 needs a value"
      case $1 in
        --scene) scene=$2 ;;
        --grid) grid=$2 ;;
        --size) size=$2 ;;
        --focal) focal=$2 angle= ;;
        --angle) angle=$2 ;;
        --spacing) spacing=$2 disparity= ;;
        --disparity) disparity=$2 ;;
        --eye) eye=$2 ;;
        --look-at) look_at=$2 ;;
        --heldout) heldout=$2 ;;
        --max-disp) max_disp=$2 ;;
      esac
      shift 2 ;;
    --render-only) render_only=1; shift ;;
    *) usage "unknown argument '$1'" ;;
  esac
done
[[ $grid =~ ^[0-9]+x[0-9]+$ ]] || usage "--grid '$grid' is not COLSxROWS"
[[ $size =~ ^[0-9]+x[0-9]+$ ]] || usage "--size '$size' is not WxH"
[[ $heldout == centres || $heldout == all ]] || usage "--heldout '$heldout' is not centres or all"
cols=${grid%x*} rows=${grid#*x} width=${size%x*} height=${size#*x}
((cols >= 2 && rows >= 2)) || usage "--grid $grid: a field needs at least 2x2 cameras"
[[ -f $scene ]] || usage "scene '$scene' does not exist"
scene=$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")
command -v povray >/dev/null || { echo "povray_field.sh: povray is not installed (apt-get install povray)" >&2; exit 2; }
((render_only)) || [[ -x $rayset ]] || { echo "povray_field.sh: $rayset not built (make build)" >&2; exit 2; }
[[ -e $out ]] && { echo "povray_field.sh: $out exists; name a new folder" >&2; exit 2; }

# The camera frame in POV-Ray coordinates: forward F = eye → look-at, right R = y × F, up
# U = F × R (POV-Ray's own right/up/direction triple is x, y, z), the focal length in pixels and
# the spacing. Printed as "Fx Fy Fz Rx Ry Rz Ux Uy Uz focal spacing".
frame=$(awk -v e="$eye" -v l="$look_at" -v w="$width" -v focal="$focal" -v angle="$angle" \
  -v spacing="$spacing" -v disparity="$disparity" 'BEGIN {
  split(e, p, ","); split(l, q, ",")
  fx = q[1] - p[1]; fy = q[2] - p[2]; fz = q[3] - p[3]; dist = sqrt(fx * fx + fy * fy + fz * fz)
  if (dist == 0) { print "eye and look-at coincide" > "/dev/stderr"; exit 1 }
  fx /= dist; fy /= dist; fz /= dist
  rx = fz; ry = 0; rz = -fx; n = sqrt(rx * rx + rz * rz)   # y × F
  if (n < 1e-9) { print "the viewing direction is vertical" > "/dev/stderr"; exit 1 }
  rx /= n; rz /= n
  ux = fy * rz - fz * ry; uy = fz * rx - fx * rz; uz = fx * ry - fy * rx   # F × R
  if (angle != "") focal = w / 2 / (sin(angle * 3.14159265358979 / 360) / cos(angle * 3.14159265358979 / 360))
  if (disparity != "") spacing = disparity * dist / focal
  printf "%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f %.6f %.6f\n", fx, fy, fz, rx, ry, rz, ux, uy, uz, focal, spacing
}') || usage "bad --eye/--look-at"
read -r fx fy fz rx ry rz ux uy uz focal spacing <<<"$frame"
mkdir -p "$out/field" "$out/heldout"
wrapper=$out/camera.pov
printf '// The scene with the camera of one view (scripts/povray_field.sh).\n#include "%s"\n%s\n' "$scene" \
  'camera { perspective location <RS_X, RS_Y, RS_Z> right RS_W * <RS_RX, RS_RY, RS_RZ>
  up RS_H * <RS_UX, RS_UY, RS_UZ> direction RS_F * <RS_FX, RS_FY, RS_FZ> }' >"$wrapper"

# Renders grid coordinates (u, v) — column and row, fractional between grid points — to
# DIR/NAME.png and prints its transforms.json frame. A POV-Ray point (x, y, z) is rayset's
# (x, -y, z); a camera's OpenGL axes (right, up, backward) are then (M R, M U, -M F), M = diag(1, -1, 1).
render() {
  local dir=$1 name=$2 u=$3 v=$4
  local pose
  pose=$(awk -v e="$eye" -v u="$u" -v v="$v" -v s="$spacing" -v c="$cols" -v r="$rows" \
    -v rx="$rx" -v ry="$ry" -v rz="$rz" -v ux="$ux" -v uy="$uy" -v uz="$uz" 'BEGIN {
    split(e, p, ","); a = (u - (c - 1) / 2) * s; b = ((r - 1) / 2 - v) * s
    printf "%.9f %.9f %.9f", p[1] + a * rx + b * ux, p[2] + a * ry + b * uy, p[3] + a * rz + b * uz }')
  local x y z
  read -r x y z <<<"$pose"
  nice -n 10 povray +I"$wrapper" +O"$dir/$name.png" +W"$width" +H"$height" +FN -D +A0.2 +AM2 +R2 \
    +L"$(dirname "$scene")" Declare=RS_X="$x" Declare=RS_Y="$y" Declare=RS_Z="$z" \
    Declare=RS_W="$width" Declare=RS_H="$height" Declare=RS_F="$focal" \
    Declare=RS_RX="$rx" Declare=RS_RY="$ry" Declare=RS_RZ="$rz" \
    Declare=RS_UX="$ux" Declare=RS_UY="$uy" Declare=RS_UZ="$uz" \
    Declare=RS_FX="$fx" Declare=RS_FY="$fy" Declare=RS_FZ="$fz" >/dev/null 2>"$dir/$name.log" ||
    { echo "povray_field.sh: povray failed on $name (see $dir/$name.log)" >&2; exit 1; }
  rm -f "$dir/$name.log"
  awk -v n="$name" -v x="$x" -v y="$y" -v z="$z" -v rx="$rx" -v ry="$ry" -v rz="$rz" \
    -v ux="$ux" -v uy="$uy" -v uz="$uz" -v fx="$fx" -v fy="$fy" -v fz="$fz" 'BEGIN {
    f = "%.9f, %.9f, %.9f, %.9f"
    printf "    {\"file_path\": \"%s.png\", \"transform_matrix\": [[" f "], [" f "], [" f "], [0, 0, 0, 1]]}\n",
      n, rx, ux, -fx, x, -ry, -uy, fy, -y, rz, uz, -fz, z }'
}

# Writes DIR/transforms.json from frames given on stdin, one per line.
write_transforms() {
  local dir=$1
  {
    printf '{"w": %d, "h": %d, "fl_x": %s, "fl_y": %s, "cx": %s, "cy": %s, "camera_model": "PINHOLE",\n "frames": [\n' \
      "$width" "$height" "$focal" "$focal" "$(awk -v w="$width" 'BEGIN { print w / 2 }')" \
      "$(awk -v h="$height" 'BEGIN { print h / 2 }')"
    awk 'NR > 1 { printf ",\n" } { printf "%s", $0 } END { printf "\n]}\n" }'
  } >"$dir/transforms.json"
}

# The held-out grid coordinates, one "u v" a line.
heldout_points() {
  local r c
  for ((r = 0; r < rows - 1; ++r)); do
    for ((c = 0; c < cols - 1; ++c)); do echo "$c.5 $r.5"; done
  done
  [[ $heldout == all ]] || return 0
  for ((c = 0; c < cols - 1; ++c)); do echo "$c.5 0"; echo "$c.5 $((rows - 1))"; done
  for ((r = 0; r < rows - 1; ++r)); do echo "0 $r.5"; echo "$((cols - 1)) $r.5"; done
  echo "0.25 0.75"
  echo "$((cols - 2)).75 $((rows - 2)).25"
}

points=$(heldout_points)
total=$((cols * rows + $(wc -l <<<"$points"))) done=0
progress() { done=$((done + 1)); printf '\rpovray_field.sh: rendered %d of %d views' "$done" "$total" >&2; }
frames=$(mktemp)
trap 'rm -f "$frames"' EXIT
for ((r = 0; r < rows; ++r)); do
  for ((c = 0; c < cols; ++c)); do
    render "$out/field" "$(printf '%04d' $((r * cols + c)))" "$c" "$r"
    progress
  done
done >"$frames"
write_transforms "$out/field" <"$frames"
i=0
while read -r u v; do
  render "$out/heldout" "$(printf '%04d' "$i")" "$u" "$v"
  progress
  i=$((i + 1))
done <<<"$points" >"$frames"
write_transforms "$out/heldout" <"$frames"
echo >&2
((render_only)) && exit 0

"$rayset" field info "$out/field/transforms.json"
"$rayset" mvs "$out/field/transforms.json" -o "$out/mvs" --max-disp "$max_disp"
"$rayset" field eval "$out/mvs/transforms.json" "$out/heldout/transforms.json" -o "$out/eval" \
  >"$out/table.txt"
cat "$out/table.txt"
