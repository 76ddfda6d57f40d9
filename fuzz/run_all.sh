#!/usr/bin/env bash
# Runs the libFuzzer targets of build-fuzz/ (the `fuzz` preset) for a bounded time each:
#   fuzz/run_all.sh [SECONDS] [TARGET...]     (default: 20 s, every target)
# FUZZ_JOBS targets run at once (default: the number of cores), each a single-threaded fuzzer, so
# every target still gets SECONDS of a core to itself.
# Each target starts from its committed seeds and regressions (read only) plus what earlier runs
# found (build-fuzz/fuzz-run/TARGET/corpus); a finding leaves its input in
# build-fuzz/fuzz-run/TARGET/artifacts/ and makes the script fail after the other targets ran.
# A summary line per target gives executions and coverage (cov: edges, ft: features).
set -uo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
shift || true
targets=("$@")
((${#targets[@]})) || targets=(transform obj obj_share mtl ply ply_share scene svg png ppm pfm spectrum stl off gltf)
bin=build-fuzz/fuzz
work=build-fuzz/fuzz-run
# Findings must stop the run at once and print a stack (UBSan's default is to continue).
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"

jobs="${FUZZ_JOBS:-$(nproc)}"

# One target: its log in $work/$t/log.txt and a one-line summary in $work/$t/summary.txt;
# fails when the fuzzer found something.
fuzz_one() {
  local t="$1"
  mkdir -p "$work/$t/corpus" "$work/$t/artifacts"
  local log="$work/$t/log.txt"
  # -rss_limit_mb / -malloc_limit_mb: a declared size that makes the parser allocate more than
  # 2 GB (or leak until the process does) is a finding, not a slow success.
  "$bin/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
    -dict="fuzz/dict/$t.dict" -artifact_prefix="$work/$t/artifacts/" -print_final_stats=1 \
    "$work/$t/corpus" "fuzz/corpus/$t" "fuzz/regressions/$t" >"$log" 2>&1
  local rc=$?
  local last execs
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  echo "$t: rc=$rc execs=${execs:-?} ${last/#*cov:/cov:}" >"$work/$t/summary.txt"
  return $rc
}

echo "== fuzz ${targets[*]} (${seconds} s each, $jobs at a time)"
running=0
for t in "${targets[@]}"; do
  if ((running >= jobs)); then
    wait -n || true
    running=$((running - 1))
  fi
  rm -f "$work/$t/summary.txt"
  fuzz_one "$t" &
  running=$((running + 1))
done
wait

failed=()
summary=()
for t in "${targets[@]}"; do
  line=$(cat "$work/$t/summary.txt" 2>/dev/null || echo "$t: rc=? (no summary)")
  summary+=("$line")
  if [[ "$line" != "$t: rc=0 "* ]]; then
    failed+=("$t")
    echo "$line"
    grep -E -m1 -A30 'ERROR: |runtime error:|==ERROR|deadly signal|out-of-memory|malloc\(' "$work/$t/log.txt" | head -40
    ls "$work/$t/artifacts/" | sed 's/^/  finding: /'
  fi
done

echo "== fuzz summary"
printf '%s\n' "${summary[@]}"
if ((${#failed[@]})); then
  echo "fuzz: findings in ${failed[*]} (inputs under $work/TARGET/artifacts/, logs in $work/TARGET/log.txt)" >&2
  exit 1
fi
