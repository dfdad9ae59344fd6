#!/usr/bin/env bash
# The scene tool on a CPU that QEMU emulates, so that every machine tests the CPUs it is not:
#   emulated_cpu_test.sh <qemu-cpu-model> <an ISA the model lacks> <shadecheck_scene> <references> <scene>...
# First the model must refuse that ISA (the emulation hides what the host has), then each scene,
# rendered with the instruction sets the program picks for itself on that CPU, must pass against
# its POV-Ray reference (on_emulated_cpu.sh). An instruction the model lacks, executed anywhere (a
# static initialiser, a library, a kernel chosen wrongly), ends the tool with SIGILL and fails.
set -uo pipefail

if (($# < 5)); then
  echo "usage: emulated_cpu_test.sh <qemu-cpu-model> <lacking-isa> <shadecheck_scene> <references> <scene>..." >&2
  exit 2
fi
cpu="$1" lacking="$2" tool="$3" references="$4"
shift 4
run="$(dirname "$0")/on_emulated_cpu.sh"

if ! command -v qemu-x86_64 >/dev/null; then
  echo "skipped: qemu-x86_64 is not installed (Debian's qemu-user; scripts/install-deps installs it)"
  exit 77
fi

first="$references/$1"
refusal=$(SHADECHECK_ISA="$lacking" qemu-x86_64 -cpu "$cpu" "$tool" compare "$first/scene.json" "$first/povray.exr" 2>&1)
code=$?
if ((code != 2)) || ! grep -q "lacks it" <<<"$refusal"; then
  grep -v "^qemu-x86_64: warning: TCG doesn't support" <<<"$refusal"
  echo "FAIL: on $cpu, SHADECHECK_ISA=$lacking should be refused as an ISA the CPU lacks (exit 2); got exit $code"
  exit 1
fi

failed=0
for scene in "$@"; do
  if output=$("$run" "$cpu" "$tool" compare "$references/$scene/scene.json" "$references/$scene/povray.exr" 2>&1); then
    echo "pass: $scene on $cpu"
  else
    echo "$output" | tail -20
    failed=1
  fi
done
exit "$failed"
