#!/usr/bin/env bash
# expect_output.sh EXPECTED -- COMMAND [ARGS...]
# Runs COMMAND; fails unless it exits 0 and its standard output equals the
# file EXPECTED exactly (a diff is printed). Unlike a ctest pass regex, a
# crash or an error exit after the right output still fails.
set -uo pipefail
expected="$1"; shift
[ "$1" = "--" ] && shift
out="$(mktemp)"; trap 'rm -f "$out"' EXIT
"$@" >"$out"
rc=$?
if [ "$rc" -ne 0 ]; then
  echo "FAIL: '$*' exited $rc (expected 0); its output:" >&2
  cat "$out" >&2
  exit 1
fi
if ! diff -u "$expected" "$out"; then
  echo "FAIL: the output of '$*' differs from $expected (diff above: - expected, + actual)" >&2
  exit 1
fi
echo "ok: '$*' exited 0 with the expected output"
