#!/usr/bin/env bash
# Issue 6 measurements: speed-up of one fixed sweep for 1 process x 1 thread,
# 1 x 2 threads, 2 processes x 1 thread (mpirun), and the journal's overhead
# per task (fflush + fsync of one record). Medians of REPS runs.
#   bash bench/bench_scaling.sh [BUILD] [MPI_BUILD]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
mbuild=${2:-$root/build-mpi}
REPS=${REPS:-3}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"   # median, before_after
A=(sweep --v 0.02:0.3:12 --radius 12 --orientations 4 --integrator sym4 --quiet)
ntasks=48
t() {  # t LABEL CMD...: median wall seconds
  local ts=""
  for _ in $(seq "$REPS"); do
    rm -f "$tmp"/j "$tmp"/out*
    local s e
    s=$(date +%s.%N)
    "$@" >/dev/null
    e=$(date +%s.%N)
    ts="$ts $(awk "BEGIN { print $e - $s }")"
  done
  echo $ts | tr ' ' '\n' | median
}
t11=$(t "$build/diskimpact" "${A[@]}" --threads 1 --out "$tmp/out.csv")
t12=$(t "$build/diskimpact" "${A[@]}" --threads 2 --out "$tmp/out.csv")
printf "%-28s %8s %8s\n" layout wall_s speedup
printf "%-28s %8.2f %8.2f\n" "1 process x 1 thread" "$t11" 1
printf "%-28s %8.2f %8.2f\n" "1 process x 2 threads" "$t12" "$(awk "BEGIN { print $t11 / $t12 }")"
if [ -x "$mbuild/diskimpact" ] && command -v mpirun >/dev/null; then
  t21=$(t mpirun -n 2 "$mbuild/diskimpact" "${A[@]}" --threads 1 --out "$tmp/out.csv")
  t22=$(t mpirun -n 2 --oversubscribe "$mbuild/diskimpact" "${A[@]}" --threads 2 --out "$tmp/out.csv")
  printf "%-28s %8.2f %8.2f\n" "2 processes x 1 thread" "$t21" "$(awk "BEGIN { print $t11 / $t21 }")"
  printf "%-28s %8.2f %8.2f\n" "2 processes x 2 threads (4 on 2 cores)" "$t22" "$(awk "BEGIN { print $t11 / $t22 }")"
else
  echo "(no MPI build at $mbuild: cmake -B build-mpi -DDI_ENABLE_MPI=ON)"
fi
tj=$(t "$build/diskimpact" "${A[@]}" --threads 1 --out "$tmp/out.csv" --journal "$tmp/j")
printf "journal: %.2f s with, %.2f s without, %d tasks: %.2f ms per task\n" "$tj" "$t11" $ntasks \
  "$(awk "BEGIN { print ($tj - $t11) * 1000 / $ntasks }")"
