#!/usr/bin/env bash
# The camera-field benchmark on scenes nobody here made: renders the POV-Ray fields of
# bench/povray/fields.txt (Debian's povray-examples) with scripts/povray_field.sh, unless OUT
# holds them already, computes their disparities with `rayset mvs`, and scores every method on
# their held-out views with build/bench/field_table.
#
#   scripts/povray_bench.sh OUT [NAME ...]     (default: every field of the list)
#
# OUT/NAME: the field (kept between runs: rendering is the slow part), OUT/NAME/mvs: its
# disparities (made again on every run), OUT/pictures: the worst views, OUT/table.txt: the
# table. Needs `povray` and `povray-examples`; RAYSET and FIELD_TABLE name other binaries.
set -euo pipefail

here=$(cd "$(dirname "$0")/.." && pwd)
rayset=${RAYSET:-$here/build/rayset}
field_table=${FIELD_TABLE:-$here/build/bench/field_table}
examples=${POVRAY_EXAMPLES:-/usr/share/doc/povray/examples}
list=$here/bench/povray/fields.txt

out=${1:-}
[[ -n $out ]] || { echo "povray_bench.sh: name an output folder" >&2; exit 2; }
shift
for binary in "$rayset" "$field_table"; do
  [[ -x $binary ]] || { echo "povray_bench.sh: $binary not built" >&2; exit 2; }
done
[[ -d $examples ]] || { echo "povray_bench.sh: no $examples (apt-get install povray-examples)" >&2; exit 2; }
mkdir -p "$out"
rm -rf "$out/pictures"
mkdir "$out/pictures"

args=()
while read -r name set scene eye look_at angle grid disparity max_disp; do
  [[ -z $name || $name == \#* ]] && continue
  if (($#)); then
    wanted=0
    for n in "$@"; do [[ $n == "$name" ]] && wanted=1; done
    ((wanted)) || continue
  fi
  if [[ ! -e $out/$name/heldout/transforms.json ]]; then
    rm -rf "${out:?}/$name"
    echo "povray_bench.sh: rendering $name ($set)" >&2
    "$here/scripts/povray_field.sh" "$out/$name" --scene "$examples/$scene" --eye "$eye" \
      --look-at "$look_at" --angle "$angle" --grid "$grid" --size 320x240 \
      --disparity "$disparity" --heldout all --render-only
  fi
  rm -rf "${out:?}/$name/mvs"
  range=()
  [[ $max_disp == auto ]] || range=(--max-disp "$max_disp")
  "$rayset" mvs "$out/$name/field/transforms.json" -o "$out/$name/mvs" "${range[@]}" \
    >"$out/$name/mvs.log" 2>&1 || { cat "$out/$name/mvs.log" >&2; exit 1; }
  args+=("$name" "$out/$name/mvs/transforms.json" "$out/$name/heldout/transforms.json")
done <"$list"
((${#args[@]})) || { echo "povray_bench.sh: no field of $list is named $*" >&2; exit 2; }
"$field_table" "$out/pictures" "${args[@]}" | tee "$out/table.txt"
