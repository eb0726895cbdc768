#!/usr/bin/env python3
"""Runs the firmware image under QEMU (mps2-an500, Cortex-M7) and its host twin, and compares
each RTI step's statuses, QP iteration count (where printed) and u0. A step is named by its
number, or `<solver>:<number>` in an image with several solvers.

Tolerance: |u0_target - u0_host| <= 1e-6 * max(1, |u0_host|) per entry. Both sides run the same
code on IEEE doubles; they differ in the libm (newlib's sqrt against glibc's is exact either way)
and in how the compiler orders sums (the host's SSE2 kernels against the Cortex-M7's scalar code),
so each QP is solved to its tolerance (1e-8 in the residuals) along slightly different iterates.
1e-6 is 100x that tolerance, scaled by the size of the control (deg/s and thrust fractions
of order 1..10); measured differences are printed. A float build (--tolerance 1e-3) rounds every
operation to 24 bits: its QPs stop at 1e-4 (qp::IpmOptions::defaults<float>) along iterates that
the two compilers' orderings move by float's rounding, so its tolerance is 10x that stopping
tolerance (docs/precision.md).

Under `-icount shift=0` QEMU's virtual clock advances 1 ns per instruction: the image's APB timer
(25 MHz) then counts one tick per 40 instructions, which its calibration line checks on this QEMU
(in an image that prints ticks).

usage: compare_with_qemu.py --qemu QEMU --image ELF --host HOST_EXE [--size arm-none-eabi-size]
                           [--tolerance T]
"""
import argparse
import re
import struct
import subprocess
import sys

TOLERANCE = 1e-6
INSTRUCTIONS_PER_TICK = 40  # 1e9 ns/s / 25e6 ticks/s at 1 instruction per ns


def steps(text):
    out = {}
    for line in text.splitlines():
        m = re.match(r"step ((?:\w+:)?\d+) preparation (\w+) feedback (\w+)"
                     r"(?: qp_iterations (\d+))? u0((?: [0-9a-f]{16})+)(?: ticks (\d+) (\d+))?$", line)
        if m:
            u0 = [struct.unpack(">d", bytes.fromhex(h))[0] for h in m.group(5).split()]
            ticks = (int(m.group(6)), int(m.group(7))) if m.group(6) else None
            iterations = int(m.group(4)) if m.group(4) else None
            out[m.group(1)] = (m.group(2), m.group(3), iterations, u0, ticks)
    return out


def run_qemu(qemu, image):
    cmd = [qemu, "-M", "mps2-an500", "-nographic", "-semihosting-config",
           "enable=on,target=native", "-icount", "shift=0", "-kernel", image]
    # without a semihosting chardev QEMU writes the guest's console output to its stderr
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=240)
    return r.returncode, r.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--qemu", required=True)
    ap.add_argument("--image", required=True)
    ap.add_argument("--host", required=True)
    ap.add_argument("--size")
    ap.add_argument("--tolerance", type=float, default=TOLERANCE)
    a = ap.parse_args()
    if a.size:
        print(subprocess.run([a.size, a.image], capture_output=True, text=True).stdout, end="")
    rc, target_text = run_qemu(a.qemu, a.image)
    print(target_text, end="")
    host = subprocess.run([a.host], capture_output=True, text=True)
    target, reference = steps(target_text), steps(host.stdout)
    ok = rc == 0 and host.returncode == 0 and target and target.keys() == reference.keys()
    timed = any(step[4] for step in target.values())
    m = re.search(r"calibration instructions (\d+) ticks (\d+)", target_text)
    if timed and (not m or int(m.group(1)) != INSTRUCTIONS_PER_TICK * int(m.group(2))):
        print("calibration: the timer does not count 1 tick per 40 instructions here")
        ok = False
    worst = 0.0
    for k in sorted(reference, key=lambda name: (name.rpartition(":")[0], int(name.rpartition(":")[2]))):
        if k not in target:
            continue
        tp, tf, tit, tu, ticks = target[k]
        hp, hf, hit, hu, _ = reference[k]
        diff = max(abs(t - h) / max(1.0, abs(h)) for t, h in zip(tu, hu))
        worst = max(worst, diff)
        same = (tp, tf) == (hp, hf) and diff <= a.tolerance
        ok = ok and same
        line = f"step {k}: statuses {tp}/{tf} (host {hp}/{hf}), "
        if tit is not None:
            line += f"QP iterations {tit} (host {hit}), "
        line += f"largest scaled u0 difference {diff:.3g}"
        if ticks:
            line += (f"; instructions: preparation {ticks[0] * INSTRUCTIONS_PER_TICK / 1e6:.2f} M, "
                     f"feedback {ticks[1] * INSTRUCTIONS_PER_TICK / 1e6:.2f} M")
        print(line + ("" if same else "  MISMATCH"))
    print(f"largest scaled u0 difference {worst:.3g} (tolerance {a.tolerance:g}); "
          f"QEMU exit {rc}, host exit {host.returncode}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
