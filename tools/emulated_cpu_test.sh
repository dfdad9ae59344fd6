#!/usr/bin/env bash
# The scene tool on a CPU that QEMU emulates, so that every machine tests the CPUs it is not:
#   emulated_cpu_test.sh <qemu-cpu-model> <an ISA the model lacks> <shadecheck_scene> <references> <scene>...
# First the model must refuse that ISA (the emulation hides what the host has), then each scene,
# rendered with the instruction sets the program picks for itself on that CPU, must pass against
# its POV-Ray reference. An instruction the model lacks, executed anywhere (a static initialiser,
# a library, a kernel chosen wrongly), ends the tool with SIGILL and fails the scene.
set -uo pipefail

if (($# < 5)); then
  echo "usage: emulated_cpu_test.sh <qemu-cpu-model> <lacking-isa> <shadecheck_scene> <references> <scene>..." >&2
  exit 2
fi
cpu="$1" lacking="$2" tool="$3" references="$4"
shift 4

if ! command -v qemu-x86_64 >/dev/null; then
  echo "skipped: qemu-x86_64 is not installed (Debian's qemu-user; scripts/install-deps installs it)"
  exit 77
fi

log=$(mktemp)
trap 'rm -f "$log"' EXIT
# Runs the tool on the emulated CPU; QEMU's warnings about host features it leaves out are dropped.
emulated() {
  env -u SHADECHECK_ISA "$@" >"$log" 2>&1
}
show() { grep -v "^qemu-x86_64: warning: TCG doesn't support" "$log"; }
# "exit N", with the signal named where the process was killed by one (132: SIGILL).
describe() { echo "exit $1$( (($1 > 128)) && echo " (killed by $(kill -l $(($1 - 128))))")"; }

first="$references/$1"
emulated SHADECHECK_ISA="$lacking" qemu-x86_64 -cpu "$cpu" "$tool" compare "$first/scene.json" "$first/povray.exr"
code=$?
if ((code != 2)) || ! grep -q "lacks it" "$log"; then
  show
  echo "FAIL: on $cpu, SHADECHECK_ISA=$lacking should be refused as an ISA the CPU lacks (exit 2); got $(describe $code)"
  exit 1
fi

failed=0
for scene in "$@"; do
  emulated qemu-x86_64 -cpu "$cpu" "$tool" compare "$references/$scene/scene.json" "$references/$scene/povray.exr"
  code=$?
  if ((code == 0)); then
    echo "pass: $scene on $cpu"
  else
    show
    echo "FAIL: $scene on $cpu: $(describe $code)"
    failed=1
  fi
done
exit "$failed"
