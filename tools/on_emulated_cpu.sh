#!/usr/bin/env bash
# Runs a program on a CPU that QEMU emulates, as a test:
#   on_emulated_cpu.sh <qemu-cpu-model> [--expect REGEX] <program> [args...]
# Passes when the program exits 0 and, with --expect, its output has a line matching REGEX (an
# extended grep pattern). Exits 77, a skip, where qemu-x86_64 is not installed. SHADECHECK_ISA is
# unset, so the program picks its instruction sets from the emulated CPU; QEMU's warnings about
# host features its emulator leaves out are dropped.
set -uo pipefail

usage="usage: on_emulated_cpu.sh <qemu-cpu-model> [--expect REGEX] <program> [args...]"
(($# >= 2)) || { echo "$usage" >&2; exit 2; }
cpu="$1"
shift
expect=""
if [[ "$1" == "--expect" ]]; then
  (($# >= 3)) || { echo "$usage" >&2; exit 2; }
  expect="$2"
  shift 2
fi
if ! command -v qemu-x86_64 >/dev/null; then
  echo "skipped: qemu-x86_64 is not installed (Debian's qemu-user; scripts/install-deps installs it)"
  exit 77
fi

log=$(mktemp)
trap 'rm -f "$log"' EXIT
env -u SHADECHECK_ISA qemu-x86_64 -cpu "$cpu" "$@" >"$log" 2>&1
code=$?
grep -v "^qemu-x86_64: warning: TCG doesn't support" "$log"
if ((code != 0)); then
  echo "FAIL: $1 on $cpu: exit $code$( ((code > 128)) && echo " (killed by $(kill -l $((code - 128))))")"
  exit 1
fi
if [[ -n "$expect" ]] && ! grep -Eq -- "$expect" "$log"; then
  echo "FAIL: $1 on $cpu: no line of its output matches '$expect'"
  exit 1
fi
