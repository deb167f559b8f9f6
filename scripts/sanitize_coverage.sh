#!/usr/bin/env bash
# Does the sanitizer job (make test-sanitize: ctest -LE 'slow|heavy|nosan') still execute
# every function and line of src/, app/ and include/ that the job would execute with the
# nosan tests included? (docs/testing.md). Builds a gcc --coverage tree, runs each test of
# the job alone with its own GCOV_PREFIX, and compares the union of the executed lines with
# and without the tests labelled nosan. Exits 1 if a function would be lost.
#   bash scripts/sanitize_coverage.sh [BUILD_DIR [OUT_DIR]]   (default build-cov, build-cov/per-test)
# DI_COV_REUSE=1 keeps the per-test data of an earlier run (same build) and runs only the missing tests.
# Takes about as long as the Release suite at -O1 (~15 min on the loaded 2-core machine).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
b=$(realpath -m "${1:-$root/build-cov}")
out=$(realpath -m "${2:-$b/per-test}")
if [ ! -f "$b/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$b" -DCMAKE_BUILD_TYPE=Cov -DCMAKE_C_FLAGS_COV="-O1 --coverage" \
    -DCMAKE_EXE_LINKER_FLAGS=--coverage -DCMAKE_SHARED_LINKER_FLAGS=--coverage -DDI_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$b" -j"${JOBS:-2}" >/dev/null
cd "$b"
# the sanitizer job's tests, nosan ones included (python and install_consumer exist only
# outside the sanitizer build)
ctest -N -LE 'slow|heavy' | sed -nE 's/^ *Test +#[0-9]+: (.*)$/\1/p' | grep -vxE 'python|install_consumer' >"$out.all"
ctest -N -L nosan | sed -nE 's/^ *Test +#[0-9]+: (.*)$/\1/p' >"$out.nosan"
# coverage data of an earlier build does not match a rebuilt tree: start afresh unless told
[ "${DI_COV_REUSE:-0}" = 1 ] || rm -rf "$out"
mkdir -p "$out"
while read -r t; do
  [ -d "$out/$t" ] && continue
  rm -rf "$out/$t.tmp"
  GCOV_PREFIX="$out/$t.tmp" ctest -R "^$t\$" --timeout 1800 >"$out/$t.log" 2>&1 || echo "note: $t failed (coverage still counted)"
  mv "$out/$t.tmp" "$out/$t"
done <"$out.all"
python3 - "$root" "$b" "$out" <<'PY'
import glob, json, os, subprocess, sys
root, b, out = sys.argv[1] + '/', sys.argv[2], sys.argv[3]
def executed(t):
    lines, funcs = set(), set()
    base = f'{out}/{t}' + b
    for gcda in glob.glob(base + '/**/*.gcda', recursive=True):
        gcno = gcda[:-5] + '.gcno'
        if not os.path.exists(gcno):
            os.symlink(b + gcda[len(base):-5] + '.gcno', gcno)
        js = subprocess.run(['gcov', '-j', '-t', '-o', os.path.dirname(gcda), gcda], capture_output=True, text=True,
                            cwd=root).stdout
        for chunk in js.splitlines():
            if not chunk.strip():
                continue
            for f in json.loads(chunk)['files']:
                fn = f['file'][len(root):] if f['file'].startswith(root) else f['file']
                if not fn.startswith(('src/', 'app/', 'include/')):
                    continue
                lines |= {f'{fn}:{l["line_number"]}' for l in f['lines'] if l['count'] > 0}
                funcs |= {f'{fn}:{g["name"]}' for g in f.get('functions', []) if g['execution_count'] > 0}
    return lines, funcs
tests = open(out + '.all').read().split()
nosan = set(open(out + '.nosan').read().split())
cov = {t: executed(t) for t in tests}
L = set().union(*(cov[t][0] for t in tests)); F = set().union(*(cov[t][1] for t in tests))
Lk = set().union(*(cov[t][0] for t in tests if t not in nosan)); Fk = set().union(*(cov[t][1] for t in tests if t not in nosan))
print(f'sanitizer job with the nosan tests: {len(F)} functions, {len(L)} lines; without them: {len(Fk)}, {len(Lk)}')
for x in sorted(L - Lk, key=lambda s: (s.rsplit(':', 1)[0], int(s.rsplit(':', 1)[1]))):
    f, n = x.rsplit(':', 1)
    print(f'  line lost: {x}: {open(root + f).read().splitlines()[int(n) - 1].strip()[:90]}')
for x in sorted(F - Fk):
    print(f'  FUNCTION LOST: {x}')
sys.exit(1 if F - Fk else 0)
PY
