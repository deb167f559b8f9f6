#!/usr/bin/env bash
# Naming convention (STYLE.md 1): every symbol the library exports starts with
# di_ (checked with nm, as REBOUND's CI does).
set -u
LIB=${DI_LIB:?set DI_LIB to libdiskimpact.a}
bad=$(nm -g --defined-only "$LIB" | awk 'NF == 3 && $2 ~ /^[TDBRC]$/ { print $3 }' | grep -v -e '^di_' -e '^\.gomp_critical_user_' -e '^__odr_asan' -e '^__asan' | sort -u)   # OpenMP critical-section locks and ASan's ODR markers are not ours
n=$(nm -g --defined-only "$LIB" | awk 'NF == 3 && $2 ~ /^[TDBRC]$/' | wc -l)
if [ -z "$bad" ] && [ "$n" -gt 50 ]; then
  echo "PASS: all $n exported symbols start with di_"
  echo "1 passed, 0 failed"
else
  echo "FAIL: exported symbols without the di_ prefix (of $n):"
  echo "$bad" | sed 's/^/    /'
  echo "0 passed, 1 failed"
  exit 1
fi
