#!/usr/bin/env bash
# Bad input to the CLI: every case must exit with status 2, print exactly one
# line on stderr that names the option, print nothing on stdout, and leave no
# output file behind. A blow-up (dt far too large) must exit 3 with no result.
set -u
BIN=${DI_BIN:?set DI_BIN to the diskimpact binary}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0
fail=0
check() {  # check STATUS WORD -- args...
  local want=$1 word=$2
  shift 3
  rm -f "$tmp"/out*
  "$BIN" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$tmp/stderr")
  local ok=1
  [ "$rc" -eq "$want" ] || ok=0
  [ "$lines" -eq 1 ] || ok=0
  grep -q -- "$word" "$tmp/stderr" || ok=0
  [ -s "$tmp/stdout" ] && ok=0
  compgen -G "$tmp/out*" >/dev/null && ok=0
  if [ $ok -eq 1 ]; then
    pass=$((pass + 1))
    echo "PASS: $* -> $rc: $(cat "$tmp/stderr")"
  else
    fail=$((fail + 1))
    echo "FAIL: $* -> rc $rc (want $want), stderr lines $lines (want 1, containing '$word'):"
    sed 's/^/    /' "$tmp/stderr" "$tmp/stdout"
    ls "$tmp"
  fi
}
O="$tmp/out.csv"
check 2 "--v" -- impact --v 0
check 2 "--v" -- impact --v -0.1
check 2 "--v" -- impact --v 0.1x
check 2 "--v" -- impact --v nan
check 2 "--v" -- impact --v inf
check 2 "--v" -- impact --v ""
check 2 "--v" -- impact
check 2 "--v" -- impact --v
check 2 "--v" -- impact --v --json
check 2 "--radius" -- impact --v 0.1 --radius 1.9
check 2 "--radius" -- impact --v 0.1 --radius abc
check 2 "--a0" -- impact --v 0.1 --a0 0
check 2 "--a0" -- impact --v 0.1 --a0 -5
check 2 "--dt" -- impact --v 0.1 --dt 0
check 2 "--integrator" -- impact --v 0.1 --integrator euler
check 2 "--model" -- impact --v 0.1 --model sphere
check 2 "--wall" -- impact --v 0.1 --wall some
check 2 "--theta" -- impact --v 0.1 --theta 1e9
check 2 "--temperature" -- impact --v 0.1 --temperature -1
check 2 "--seed" -- impact --v 0.1 --seed -3
check 2 "--frobnicate" -- impact --v 0.1 --frobnicate
check 2 "--json" -- impact --v 0.1 --json=1
check 2 "unexpected" -- impact 0.1
check 2 "twice" -- impact --v 0.1 --v 0.2
check 2 "--dt" -- impact --v 0.1 --trace "$tmp/out.csv" --dt -1
check 2 "--v" -- sweep --v 0.3:0.1:5 --out "$O"
check 2 "--v" -- sweep --v 0.1:0.3 --out "$O"
check 2 "--v" -- sweep --v 0.1:0.3:1 --out "$O"
check 2 "--v" -- sweep --v 0.1,,0.2 --out "$O"
check 2 "--v" -- sweep --v 0.1,0.2x --out "$O"
check 2 "--v" -- sweep --v 0:0.3:4 --out "$O"
check 2 "--orientations" -- sweep --v 0.1 --orientations 0 --out "$O"
check 2 "--samples" -- sweep --v 0.1 --samples 1.5 --out "$O"
check 2 "--threads" -- sweep --v 0.1 --threads 0 --out "$O"
check 2 "unknown command" -- frobnicate
# numerical failure: exit 3, one line, no result on stdout, no file
check 3 "numerical failure" -- impact --v 0.1 --radius 4 --integrator sym4 --dt 0.9 --json --trace "$tmp/out.csv"
check 3 "numerical failure" -- impact --v 0.1 --radius 4 --integrator rk4 --dt 1.5
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
