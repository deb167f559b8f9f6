#!/usr/bin/env bash
# Fuzz the parsers for a bounded time with libFuzzer (clang, Debian's
# clang + libclang-rt-14-dev), ASan and UBSan:
#   bash fuzz/run.sh [SECONDS]      (default 60; make fuzz)
# New interesting inputs are merged into fuzz/corpus (kept in the repository
# and replayed by test_fuzz_replay too); a crash is copied into
# tests/fuzz_corpus (so test_fuzz_replay keeps it as a regression test) and
# makes this script fail.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-60}
CC=${FUZZ_CC:-clang}
if ! command -v "$CC" >/dev/null; then
  echo "fuzz/run.sh: $CC not found; apt-get install clang libclang-rt-14-dev" >&2
  exit 2
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/gen" "$work/corpus" "$work/crash"
printf '#define DI_VERSION "fuzz"\n#define DI_GIT_HASH "fuzz"\n' >"$work/gen/di_version.h"
cp "$root"/tests/fuzz_corpus/* "$work/corpus/"
cp "$root"/fuzz/corpus/* "$work/corpus/" 2>/dev/null || true
# one object per source, FUZZ_JOBS (default 2) compiles at a time (a single clang command
# compiling all ~70 files ran on one core: ~55 s CPU, half of it the idle core's to take)
SAN="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow"
export CC SAN root work
mkdir -p "$work/obj"
ls "$root"/src/*/*.c "$root"/app/cli*.c "$root/fuzz/fuzz_parsers.c" | xargs -P "${FUZZ_JOBS:-2}" -n 1 sh -c '
  f=$1; o=$(echo "${f#"$root"/}" | tr / _); o=${o%.c}.o
  "$CC" -c -O1 -g -fsanitize=fuzzer-no-link $SAN -fno-omit-frame-pointer -fopenmp \
    -I"$root/include" -I"$root/src" -I"$work/gen" "$f" -o "$work/obj/$o"' sh
"$CC" -fsanitize=fuzzer $SAN -fopenmp "$work"/obj/*.o -o "$work/fuzz_parsers" -lgsl -lopenblas -llapacke -lm
echo "fuzz/run.sh: fuzzing the parsers for $secs s"
set +e
"$work/fuzz_parsers" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$work/crash/" \
  -print_final_stats=1 "$work/corpus" 2>"$work/log"
rc=$?
set -e
grep -E "^stat::(number_of_executed_units|new_units_added)|Done [0-9]+ runs" "$work/log" || tail -3 "$work/log"
if [ $rc -ne 0 ] || [ -n "$(ls -A "$work/crash")" ]; then
  for f in "$work"/crash/*; do
    [ -e "$f" ] || continue
    cp "$f" "$root/tests/fuzz_corpus/crash-$(sha1sum "$f" | cut -c1-12)"
  done
  grep -m5 -E "ERROR|runtime error" "$work/log" >&2 || true
  echo "fuzz/run.sh: a crash was found and added to tests/fuzz_corpus; fix it, keep the file" >&2
  exit 1
fi
"$work/fuzz_parsers" -merge=1 "$root/fuzz/corpus" "$work/corpus" 2>>"$work/log" >/dev/null
echo "fuzz/run.sh: no crash in $secs s; fuzz/corpus now holds $(ls "$root/fuzz/corpus" | wc -l) inputs"
