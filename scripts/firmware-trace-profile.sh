#!/bin/bash
# Per-function instruction profile of the f32 firmware, with inlined
# functions and their callees attributed through the call stack.
#
#   scripts/firmware-trace-profile.sh [ROOT_FUNCTION [DEPTH]]
#
# Builds firmware-sim (release, f32), runs it once in QEMU single-stepped
# with an execution trace (-singlestep -d exec,nochain: one trace line per
# executed instruction, about 11 M lines and 1.3 GB in $TMPDIR, deleted
# afterwards), and prints a tree of instructions executed under ROOT_FUNCTION
# (default taem_trajectory::analyse_trajectory_point), summed over all
# trajectory points, DEPTH levels deep (default 4). Needs qemu-system-arm,
# llvm-objdump and llvm-addr2line (Debian package llvm) and python3.
# Sums are over the whole run: divide by the number of points for a mean.
# Honours CARGO_TARGET_DIR (a relative one is taken from firmware-sim/).
set -euo pipefail
root="${1:-taem_trajectory::analyse_trajectory_point}"
depth="${2:-4}"
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here/firmware-sim"
cargo build --release --quiet
elf="${CARGO_TARGET_DIR:-target}/thumbv7em-none-eabihf/release/firmware-sim"
trace="$(mktemp "${TMPDIR:-/tmp}/firmware-trace.XXXXXX")"
trap 'rm -f "$trace"' EXIT
timeout 300 qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -nographic -monitor none \
  -serial none -icount shift=0 -semihosting-config enable=on,target=native \
  -singlestep -d exec,nochain -D "$trace" -kernel "$elf" > /dev/null
python3 "$here/scripts/firmware_trace_profile.py" "$elf" "$trace" "$root" "$depth"
