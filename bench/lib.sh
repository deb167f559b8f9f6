# Shared by the bench scripts (sourced after `set -euo pipefail`).
# median: the median of the numbers on stdin, one per line.
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
# before_after BUILD: the before/after benches' settings: root (the source tree), build (BUILD
# or root/build), new (its CLI), base (the older CLI, $BASE, required), reps ($REPS, default 3).
before_after() {
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  build=${1:-$root/build}
  new=$build/diskimpact
  base=${BASE:?set BASE to the older binary}
  reps=${REPS:-3}
}
