#!/usr/bin/env bash
# One malformed-input test: check_malformed.sh EXPECTED_EXIT SUBSTRING SHIPSIM [ARGS...]
# Runs shipsim with ARGS and passes when it exits with EXPECTED_EXIT and its output (stderr and stdout)
# contains SUBSTRING.
set -u
expected=$1
substring=$2
shift 2
output=$("$@" 2>&1 < /dev/null)
code=$?
echo "$ ${*}"
echo "$output" | head -c 4000
echo "(exit $code)"
if [ "$code" -ne "$expected" ]; then
  echo "FAILED: expected exit $expected, got $code"
  exit 1
fi
if [[ "$output" != *"$substring"* ]]; then
  echo "FAILED: the message does not contain '$substring'"
  exit 1
fi
echo "ok: exit $code, message names '$substring'"
