#!/usr/bin/env bash
# Runs a program on a CPU that QEMU emulates, as a test:
#   on_emulated_cpu.sh <qemu-cpu-model> [--isa ISA] [--exit N] [--expect REGEX] <program> [args...]
# Passes when the program exits N (default 0) and, with --expect, its output has a line matching
# REGEX (an extended grep pattern). Exits 77, a skip, where qemu-x86_64 is not installed.
# SHADECHECK_ISA is --isa where given, else unset, so that the program picks its instruction sets
# from the emulated CPU. QEMU's warnings about host features its emulator leaves out are dropped.
set -uo pipefail

usage="usage: on_emulated_cpu.sh <qemu-cpu-model> [--isa ISA] [--exit N] [--expect REGEX] <program> [args...]"
(($# >= 2)) || { echo "$usage" >&2; exit 2; }
cpu="$1"
shift
isa="" expected=0 expect=""
while [[ $# -ge 2 && "$1" == --* ]]; do
  case "$1" in
    --isa) isa="$2" ;;
    --exit) expected="$2" ;;
    --expect) expect="$2" ;;
    *) echo "$usage" >&2; exit 2 ;;
  esac
  shift 2
done
(($# >= 1)) || { echo "$usage" >&2; exit 2; }
if ! command -v qemu-x86_64 >/dev/null; then
  echo "skipped: qemu-x86_64 is not installed (Debian's qemu-user; scripts/install-deps installs it)"
  exit 77
fi

log=$(mktemp)
trap 'rm -f "$log"' EXIT
if [[ -n "$isa" ]]; then
  SHADECHECK_ISA="$isa" qemu-x86_64 -cpu "$cpu" "$@" >"$log" 2>&1
else
  env -u SHADECHECK_ISA qemu-x86_64 -cpu "$cpu" "$@" >"$log" 2>&1
fi
code=$?
grep -v "^qemu-x86_64: warning: TCG doesn't support" "$log"
if ((code != expected)); then
  echo "FAIL: $1 on $cpu: exit $code$( ((code > 128)) && echo " (killed by $(kill -l $((code - 128))))"), not $expected"
  exit 1
fi
if [[ -n "$expect" ]] && ! grep -Eq -- "$expect" "$log"; then
  echo "FAIL: $1 on $cpu: no line of its output matches '$expect'"
  exit 1
fi
