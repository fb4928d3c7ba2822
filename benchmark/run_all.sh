#!/bin/sh
# Builds the benchmarks in Release and runs every one of them, printing their
# Markdown tables on stdout (progress on stderr).
#
# usage: benchmark/run_all.sh [build-dir] [-- args passed to every benchmark]
#   build-dir defaults to build-bench (next to the sources); JOBS (default 1) sets
#   the build parallelism. Example: benchmark/run_all.sh /tmp/bb -- --max-faces 100000
#   bench_plan (every stage of `cgal_qd plan` from 20k to 1M faces) also gets
#   --timeout ${BENCH_PLAN_TIMEOUT:-900} (seconds per case; 0: none).
set -eu

here=$(cd "$(dirname "$0")" && pwd)
src=$(dirname "$here")
build="$src/build-bench"
if [ $# -gt 0 ] && [ "$1" != "--" ]; then build=$1; shift; fi
[ $# -gt 0 ] && [ "$1" = "--" ] && shift
jobs=${JOBS:-1}

cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCGAL_QD_BUILD_TESTS=OFF \
      -DCGAL_QD_BUILD_BENCHMARKS=ON >&2

# Every target named bench_* (bench_pipeline, bench_measures, bench_plan, ... if present).
targets=$(cmake --build "$build" --target help | sed -n -e 's/^\.\.\. \(bench_[A-Za-z0-9_]*\).*/\1/p' -e 's/^\(bench_[A-Za-z0-9_]*\): .*/\1/p' | sort -u)
if [ -z "$targets" ]; then
  echo "run_all.sh: no bench_* target found in $build" >&2
  exit 1
fi

status=0
for t in $targets; do
  cmake --build "$build" --target "$t" -j"$jobs" >&2
  exe=$(find "$build" -type f -perm -u+x -name "$t" | head -n 1)
  if [ -z "$exe" ]; then
    echo "run_all.sh: built $t but cannot find its executable" >&2
    status=1
    continue
  fi
  echo "## $t"
  echo
  if [ "$t" = bench_plan ]; then
    "$exe" --timeout "${BENCH_PLAN_TIMEOUT:-900}" "$@" || status=$?
  else
    "$exe" "$@" || status=$?
  fi
  echo
done
exit $status
