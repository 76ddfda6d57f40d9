#!/usr/bin/env bash
# A rank that fails ends the whole mpirun with a message and a non-zero status, never a hang.
# usage: check_distributed_failure.sh SOFTGFX MPIEXEC SCENE WORKDIR CASE
#   missing-scene: rank 2 of 3 is given a scene file that does not exist (it fails while preparing);
#   other-arguments: rank 2 is given another image width;
#   rank-dies: rank 2 is a process that exits at once with status 3;
#   killed-mid-run: rank 2 is killed (SIGKILL) 0.2 s into a larger render, long before any rank can
#   have finished (start-up alone takes longer), while the ranks start, prepare and draw their shares
#   or wait for one another: mpirun ends the others and says which.
set -uo pipefail
exe=$1 mpiexec=$2 scene=$3 dir=$4 case=$5
mkdir -p "$dir"
cd "$dir"
rm -f fail.png out.txt err.txt  # (from an earlier run)
common=(render "$scene" --distribute depth -o fail.png --quiet)
run=("$mpiexec" --oversubscribe --timeout 50 -n 2 "$exe" "${common[@]}" :)
case $case in
  missing-scene) "${run[@]}" -n 1 "$exe" render missing-scene.json --distribute depth -o fail.png --quiet >out.txt 2>err.txt
    status=$? want="rank 2: " ;;
  other-arguments) "${run[@]}" -n 1 "$exe" "${common[@]}" --width 20 >out.txt 2>err.txt
    status=$? want="rank 2: started with other arguments than rank 0" ;;
  rank-dies) "${run[@]}" -n 1 sh -c 'exit 3' >out.txt 2>err.txt
    status=$? want="" ;;
  killed-mid-run)
    big=(render "$scene" --distribute depth --width 2400 --height 1800 --threads 1 -o fail.png --quiet)
    "$mpiexec" --oversubscribe --timeout 50 -n 2 "$exe" "${big[@]}" : -n 1 \
      sh -c '"$0" "$@" & pid=$!; sleep 0.2; kill -9 $pid; wait $pid' "$exe" "${big[@]}" >out.txt 2>err.txt
    status=$? want="exited with non-zero status" ;;
  *) echo "unknown case $case" >&2; exit 2 ;;
esac
cat err.txt
[[ $status -ne 0 ]] || { echo "the run succeeded although a rank failed" >&2; exit 1; }
[[ -z $want ]] || grep -qF "$want" err.txt || { echo "no message '$want' on stderr" >&2; exit 1; }
[[ ! -e fail.png ]] || { echo "fail.png was written although the run failed" >&2; exit 1; }
echo "case $case: exit status $status"
