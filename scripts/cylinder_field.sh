#!/usr/bin/env bash
# A cylindrical camera field of the built-in scene with disparities from rayset's own matching
# (`rayset mvs`: rectified neighbouring pairs, the range from the data), evaluated on its
# held-out views against the ray-traced truth, beside the same field with the scene's exact
# disparities (docs/camera_field.md).
#
#   scripts/cylinder_field.sh [OUT] [COLSxROWS] [WxH] [FOCAL_PX] [SPACING_M] [extra scene field flags]
#
# OUT/field: the ray-traced field with exact maps, OUT/mvs: the same views with computed maps,
# OUT/table_exact.txt and OUT/table_mvs.txt: the evaluations.
set -euo pipefail

out=${1:-cylinder-out}
grid=${2:-6x3}
size=${3:-640x480}
focal=${4:-560}
spacing=${5:-0.08}
shift $(($# < 5 ? $# : 5))
here=$(cd "$(dirname "$0")/.." && pwd)
rayset=${RAYSET:-$here/build/rayset}

[[ -x $rayset ]] || { echo "cylinder_field.sh: $rayset not built (make build)" >&2; exit 2; }
[[ -e $out ]] && { echo "cylinder_field.sh: $out exists; name a new folder" >&2; exit 2; }

"$rayset" scene field default -o "$out/field" --grid "$grid" --size "$size" --focal "$focal" \
  --spacing "$spacing" --cylinder "$@"
"$rayset" mvs "$out/field/transforms.json" -o "$out/mvs"
methods=linear,sweep,color,disparity,combined
"$rayset" field eval "$out/field/transforms.json" "$out/field/heldout/transforms.json" \
  --methods "$methods" >"$out/table_exact.txt"
"$rayset" field eval "$out/mvs/transforms.json" "$out/field/heldout/transforms.json" \
  --methods "$methods" -o "$out/eval" >"$out/table_mvs.txt"
echo "exact disparities:"
cat "$out/table_exact.txt"
echo "rayset mvs disparities:"
cat "$out/table_mvs.txt"
