"""Instruction profile of a QEMU exec trace (see firmware-trace-profile.sh).

usage: firmware_trace_profile.py ELF TRACE ROOT_FUNCTION DEPTH

A call stack is kept from the trace: a `bl`/`blx` pushes its return
address, reaching a return address on the stack pops down to it. Every
executed instruction is attributed to its inlined-function chain
(llvm-addr2line -i) under the chains of all its callers, so a function's
figure includes everything it calls, inlined or not.
"""
import collections
import re
import subprocess
import sys

elf, trace, root, depth = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])

disassembly = subprocess.run(["llvm-objdump", "-d", elf], capture_output=True, text=True).stdout
call_length = {}
line_re = re.compile(r"^\s+([0-9a-f]+):\s+((?:[0-9a-f]{2} )+)\s*(\S+)")
for line in disassembly.splitlines():
    m = line_re.match(line)
    if m and m.group(3) in ("bl", "blx"):
        call_length[int(m.group(1), 16)] = len(m.group(2).split())

counts = collections.Counter()
stack = []  # (return address, call site)
previous = None
with open(trace) as f:
    for line in f:
        if not line.startswith("Trace"):
            continue
        i = line.find("[")
        j = line.find("/", i)
        pc = int(line[j + 1 : line.find("/", j + 1)], 16)
        if previous in call_length:
            stack.append((previous + call_length[previous], previous))
        for d in range(len(stack) - 1, max(-1, len(stack) - 40), -1):
            if stack[d][0] == pc:
                del stack[d:]
                break
        counts[(tuple(site for _, site in stack), pc)] += 1
        previous = pc

addresses = sorted({a for key in counts for a in key[0] + (key[1],)})
symbolised = subprocess.run(
    ["llvm-addr2line", "-f", "-i", "-C", "-e", elf, "--addresses"] + [hex(a) for a in addresses],
    capture_output=True, text=True,
).stdout.splitlines()


def short(name):
    for _ in range(4):
        name = re.sub(r"<[^<>]*>", "", name)
    return re.sub(r"::h[0-9a-f]{16}$", "", name)


chains = {}
k = 0
current = None
while k < len(symbolised):
    if symbolised[k].startswith("0x"):
        current = int(symbolised[k], 16)
        chains[current] = []
        k += 1
    else:
        chains[current].append(short(symbolised[k]))
        k += 2

tree = collections.Counter()
total = 0
for (sites, pc), n in counts.items():
    names = []
    for a in sites + (pc,):
        for name in reversed(chains.get(a, ["?"])):
            if not names or names[-1] != name:
                names.append(name)
    start = next((i for i, name in enumerate(names) if root in name), None)
    if start is None:
        continue
    names = names[start:]
    total += n
    for d in range(1, depth + 1):
        tree[tuple(names[:d])] += n

print(f"{total} instructions under {root}")


def show(prefix):
    children = [key for key in tree if len(key) == len(prefix) + 1 and key[: len(prefix)] == prefix]
    for key in sorted(children, key=lambda key: -tree[key]):
        if tree[key] >= 0.005 * total:
            print(f"{tree[key]:10d} {'  ' * len(prefix)}{key[-1][:110]}")
            show(key)


show(())
