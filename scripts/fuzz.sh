#!/usr/bin/env bash
# Builds and runs the libFuzzer harnesses of the file readers (tests/fuzz/, docs/RELIABILITY.md).
#   bash scripts/fuzz.sh NAME SECONDS    one harness: ply dmat pose bvh seed_rig keyframe gltf glb
#   bash scripts/fuzz.sh all SECONDS     each, FUZZ_JOBS at a time (default: one per core)
# The build tree is ./build-asan (or $FUZZ_BUILD_DIR), configured when it has no CMakeCache.txt as
# clang Debug -O1 with MARIONETTE_SANITIZE=ON and MARIONETTE_FUZZ=ON. Each harness runs on a
# working copy of its seeds (tests/fuzz/corpus/NAME plus the matching files of tests/data), kept
# in $FUZZ_WORK_DIR (default <build tree>/fuzz) so that the seeds in git are never modified and
# later runs start from what earlier ones found; crash, leak and timeout inputs go to
# $FUZZ_WORK_DIR/artifacts/NAME/. FUZZ_SKIP_BUILD=1 runs the harnesses as already built. Exits
# non-zero when any harness finds something.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${FUZZ_BUILD_DIR:-$root/build-asan}"
work_dir="${FUZZ_WORK_DIR:-$build_dir/fuzz}"
all_names=(ply dmat pose bvh seed_rig keyframe gltf glb)

usage() {
  echo "usage: bash scripts/fuzz.sh NAME|all SECONDS (NAME: ${all_names[*]})" >&2
  exit 2
}

[[ $# -eq 2 ]] || usage
[[ "$2" =~ ^[0-9]+$ && "$2" -gt 0 ]] || usage
seconds="$2"
if [[ "$1" == all ]]; then
  names=("${all_names[@]}")
  target=fuzz_all
else
  [[ " ${all_names[*]} " == *" $1 "* ]] || usage
  names=("$1")
  target="fuzz_$1"
fi

if [[ "${FUZZ_SKIP_BUILD:-0}" == 1 ]]; then
  :
elif [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build_dir" -DMARIONETTE_SANITIZE=ON \
    -DMARIONETTE_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
    -DMARIONETTE_BUILD_APP=OFF -DMARIONETTE_BUILD_BENCH=OFF
fi
if [[ "${FUZZ_SKIP_BUILD:-0}" != 1 ]]; then
  cmake --build "$build_dir" --target "$target" -j"$(nproc)"
fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

# Copies the seeds of harness $1 into its working corpus $2.
copy_seeds() {
  mkdir -p "$2"
  cp "$root/tests/fuzz/corpus/$1/"* "$2/"
  case "$1" in
    bvh) cp "$root/tests/data/bvh/"*.bvh "$2/" ;;
    gltf) cp "$root/tests/data/gltf/"*.gltf "$2/" ;;
    glb) cp "$root/tests/data/gltf/"*.glb "$2/" ;;
  esac
}

# The value of libFuzzer's final statistic $2 in log $1 ("" when absent).
stat() { sed -n "s/^stat::$2: *\([0-9]*\).*/\1/p" "$1" | tail -n 1; }

# The last "cov: N ft: M" of log $1.
coverage() {
  grep -o 'cov: [0-9]* ft: [0-9]*' "$1" | tail -n 1 || true
}

# Runs harness $1 for $seconds seconds; prints its summary line; returns 1 on a finding.
run_one() {
  local name="$1"
  local exe="$build_dir/tests/fuzz/fuzz_$name"
  local corpus="$work_dir/corpus/$name"
  local artifacts="$work_dir/artifacts/$name"
  local log="$work_dir/logs/$name.log"
  mkdir -p "$artifacts" "$work_dir/logs"
  copy_seeds "$name" "$corpus"
  local before
  before="$(find "$artifacts" -type f | wc -l)"
  local rc=0 started="$SECONDS"
  "$exe" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 \
    -dict="$root/tests/fuzz/$name.dict" -artifact_prefix="$artifacts/" "$corpus" \
    >"$log" 2>&1 || rc=$?
  local elapsed=$((SECONDS - started)) after
  after="$(find "$artifacts" -type f | wc -l)"
  local executions per_second units found=none
  executions="$(stat "$log" number_of_executed_units)"
  per_second="$(stat "$log" average_exec_per_sec)"
  units="$(find "$corpus" -type f | wc -l)"
  if [[ "$rc" -ne 0 || "$after" -gt "$before" ]]; then
    found="FOUND (exit $rc; inputs in $artifacts; log $log)"
    grep -E '^==[0-9]+==ERROR|runtime error:|^SUMMARY|ALARM|out-of-memory' "$log" | head -n 5 >&2 || true
  fi
  printf 'fuzz_%s: %s s, %s executions, %s exec/s, %s, corpus %s inputs, findings: %s\n' \
    "$name" "$elapsed" "${executions:-?}" "${per_second:-?}" "$(coverage "$log")" "$units" "$found"
  [[ "$found" == none ]]
}

# The harnesses run FUZZ_JOBS at a time (default: one per core), each for the full $seconds.
jobs="${FUZZ_JOBS:-$(nproc)}"
failed=0
pids=()
for name in "${names[@]}"; do
  run_one "$name" &
  pids+=("$!")
  if ((${#pids[@]} >= jobs)); then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
exit "$failed"
