#!/usr/bin/env python3
"""Checks that code built for a wider instruction set than x86-64's baseline runs only behind the
batch kernels' run-time dispatch: in each executable given, no function free of VEX- and
EVEX-encoded instructions (AVX and up) may call or jump straight into one that has them, except
into a global or weak one that has them, except the kernel tables' entry points
(shadecheck::batch::kernelTable<...>, which the dispatcher calls only on a CPU with that ISA).
Such a call is an inline function whose copy compiled for a wider ISA won at link time: the rest
of the program would die with SIGILL on a CPU without that ISA, whatever the machine running this
check. A local callee is in the caller's own object, a kernel object's private copy (the kernels
are built with -fno-weak for that: cmake/ShadecheckOptions.cmake).

Usage: isa_leak_check.py EXECUTABLE...   Exit 0 clean, 1 a leak (each one listed), 2 bad usage."""
import re
import subprocess
import sys

ENTRY_POINT = re.compile(r"^_ZN10shadecheck5batch11kernelTableILNS_3IsaE\d+EEERKNS0_11KernelTableEv$")
# VEX/EVEX mnemonics start with 'v' (vaddps, vfmadd231ss, vmovdqu64...), save verr and verw.
WIDE = re.compile(r"^\s*[0-9a-f]+:\s+(v(?!err|erw)[a-z0-9]+)\b|%[yz]mm\d+")
BRANCH = re.compile(r"^\s*[0-9a-f]+:\s+(?:call|jmp|j[a-z]+)\s+([0-9a-f]+) <([^>+]+)>")


def local_addresses(path):
    out = subprocess.run(["nm", "--defined-only", path], capture_output=True, text=True, check=True).stdout
    return {int(p[0], 16) for p in (line.split() for line in out.splitlines()) if len(p) == 3 and p[1] == "t"}


def functions(path):
    """{address: (name, wide, [addresses called or jumped to])} from the disassembly."""
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", path], capture_output=True, text=True,
                         check=True).stdout
    table, current = {}, None
    for line in out.splitlines():
        header = re.match(r"^([0-9a-f]+) <(.+)>:$", line)
        if header:
            current = int(header.group(1), 16)
            table[current] = [header.group(2), False, []]
            continue
        if current is None:
            continue
        if WIDE.search(line):
            table[current][1] = True
        branch = BRANCH.match(line)
        if branch:
            table[current][2].append(int(branch.group(1), 16))
    return table


def main(paths):
    if not paths:
        print(__doc__, file=sys.stderr)
        return 2
    failed = 0
    for path in paths:
        table = functions(path)
        local = local_addresses(path)
        wide = {a for a, (_, w, _) in table.items() if w}
        leaks = sorted({(name, table[t][0]) for a, (name, w, targets) in table.items() if not w
                        for t in targets if t in wide and t not in local and not ENTRY_POINT.match(table[t][0])})
        for caller, callee in leaks:
            print(f"{path}: {caller}, built for the baseline, calls {callee}, which holds AVX or wider code")
        print(f"{path}: {len(wide)} functions with AVX or wider code, {len(leaks)} reached from baseline code")
        if not wide:
            print(f"{path}: no AVX code at all: is this an executable that links shadecheck::batch?")
        failed += bool(leaks) or not wide
    print(f"{len(paths) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
