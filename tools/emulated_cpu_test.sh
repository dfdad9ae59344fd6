#!/usr/bin/env bash
# The scene tool on a CPU that QEMU emulates, so that every machine tests the CPUs it is not:
#   emulated_cpu_test.sh <qemu-cpu-model> <an ISA the model lacks> <shadecheck_scene> <references> <scene>...
# First the model must refuse that ISA (the emulation hides what the host has), then each scene,
# rendered with the instruction sets the program picks for itself on that CPU, must pass against
# its POV-Ray reference. An instruction the model lacks, executed anywhere (a static initialiser,
# a library, a kernel chosen wrongly), ends the tool with SIGILL and fails. Each run goes through
# on_emulated_cpu.sh (which skips, exit 77, without QEMU).
set -uo pipefail

if (($# < 5)); then
  echo "usage: emulated_cpu_test.sh <qemu-cpu-model> <lacking-isa> <shadecheck_scene> <references> <scene>..." >&2
  exit 2
fi
cpu="$1" lacking="$2" tool="$3" references="$4"
shift 4
run="$(dirname "$0")/on_emulated_cpu.sh"

first="$references/$1"
"$run" "$cpu" --isa "$lacking" --exit 2 --expect "lacks it" "$tool" compare "$first/scene.json" "$first/povray.exr"
code=$?
if ((code != 0)); then
  ((code == 77)) || echo "FAIL: on $cpu, SHADECHECK_ISA=$lacking should be refused as an ISA the CPU lacks"
  exit "$code"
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
