#!/usr/bin/env bash
# render --distribute MODE with K processes against the one-process render, byte for byte.
# usage: check_distributed.sh SOFTGFX MPIEXEC MODE K SCENE WORKDIR [render options ...]
#   MODE tiles or depth: -o and --depth-out; frames: three frames of a 90° turn, each frame's files.
# The processes run under mpirun's own --timeout, so a stuck rank ends the run with a message.
set -euo pipefail
exe=$1 mpiexec=$2 mode=$3 k=$4 scene=$5 dir=$6
shift 6
mkdir -p "$dir"
cd "$dir"
rm -f ref* dist*
mpirun=("$mpiexec" --oversubscribe --timeout 50 -n "$k")
depth=(--depth-out)
[[ " $* " == *" --method wireframe "* || " $* " == *" --method radiosity "* ]] && depth=()
if [[ $mode == frames ]]; then
  "$exe" render "$scene" "$@" --frames 3 --orbit 90 -o ref_%d.png ${depth[@]:+--depth-out ref_%d.pfm} --quiet >/dev/null
  "${mpirun[@]}" "$exe" render "$scene" "$@" --distribute frames --frames 3 --orbit 90 -o dist_%d.png \
    ${depth[@]:+--depth-out dist_%d.pfm} --quiet >dist.txt
  files=(_0.png _1.png _2.png)
  [[ ${#depth[@]} -gt 0 ]] && files+=(_0.pfm _1.pfm _2.pfm)
else
  "$exe" render "$scene" "$@" -o ref.png ${depth[@]:+--depth-out ref.pfm} --quiet >/dev/null
  "${mpirun[@]}" "$exe" render "$scene" "$@" --distribute "$mode" -o dist.png ${depth[@]:+--depth-out dist.pfm} --quiet >dist.txt
  files=(.png)
  [[ ${#depth[@]} -gt 0 ]] && files+=(.pfm)
fi
for f in "${files[@]}"; do
  cmp "ref$f" "dist$f" || { echo "ref$f and dist$f differ (mode $mode, $k ranks)" >&2; exit 1; }
done
# Rank 0 alone prints the summary.
lines=$(wc -l <dist.txt)
[[ $lines -ge 2 && $lines -le 3 ]] || { echo "expected rank 0's summary only, got:" >&2; cat dist.txt >&2; exit 1; }
echo "mode $mode, $k ranks: ${files[*]} identical"
