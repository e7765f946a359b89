#!/usr/bin/env python3
"""Instructions one controller step executes, counted under QEMU.

Method. Debian's QEMU 7.2 ships no TCG plugins, so the count comes from its
execution trace: with -singlestep every translation block holds one guest
instruction, and -d exec,nochain logs a "Trace" line with the block's pc
each time one runs (nochain: no block jumps into the next unlogged). A
counted call runs from the line at the callee's entry up to the line at its
return address, the instruction after the harness's one bl to it
(step_instruction_count.cpp): every instruction the callee executed, its
return included, exactly and deterministically. The trace streams through a
FIFO, never to disk.

Validation. The image first calls a calibration loop whose listing this
script checks (push, then per iteration bl, bx, cmp, ite, moveq, movne,
subs, bne, then pop: 2 + 8 n instructions for n iterations); the run fails
unless the trace gives exactly that for each n. It also fails if QEMU or the
image fails, or if the worst step at the pessimistic end of the stated
cycles per instruction does not fit the control tick.

Per law and input (poses; with --legs-entry also the leg lengths, "_legs")
it prints the mean and maximum over the steps that computed forces
(GSP_OK) and the maximum over refused ones; the mix of the GSP_OK steps;
with --m4-timings, the cycles per instruction that the Cortex-M4's published
instruction timings give on the traced stream at zero wait states; and the
worst step's time range at the named part's clock, instructions x cycles per
instruction (--cpi, a range) / clock, with its share of the tick; with
--profile N, the N functions that executed most of each law's instructions
(their own, not their callees').
Python 3 standard library only.
"""
import argparse
import bisect
import collections
import os
import re
import subprocess
import sys
import tempfile
import threading

FUNCTION = re.compile(r"^([0-9a-f]+) <(.+)>:$")  # a demangled name may hold ">"
INSTRUCTION = re.compile(r"^\s*([0-9a-f]+):\s+([0-9a-f]{4}(?: [0-9a-f]{4})?)\s+(\S+)\s*(.*)$")
CALIBRATION = {"gsp_count_calibration": ["push", "bl", "cmp", "ite", "moveq", "movne", "subs", "bne", "pop"],
               "gsp_count_calibration_leaf": ["bx"]}
REGISTER_RANGE = re.compile(r"([rsd])(\d+)-[rsd](\d+)")


def calibration_count(iterations):
    # push and pop once; bl, the leaf's bx, cmp, ite, moveq, movne, subs, bne per iteration.
    return 2 + 8 * iterations


class Instruction:
    def __init__(self, address, encoding, mnemonic, operands):
        self.size = 2 * len(encoding.split())  # Thumb: one or two halfwords
        self.next = address + self.size
        self.mnemonic = mnemonic[:-2] if mnemonic.endswith((".n", ".w")) else mnemonic
        m = self.mnemonic
        self.words = 0  # registers moved by a load/store multiple
        if m.startswith(("ldm", "stm", "push", "pop", "vldm", "vstm", "vpush", "vpop")):
            self.words = register_words(operands)
        elif m.startswith(("ldrd", "strd")):
            self.words = 2
        self.load = not self.words and m.startswith(("ldr", "vldr"))
        self.store = not self.words and m.startswith(("str", "vstr"))
        self.divide = m.startswith(("vdiv", "vsqrt"))
        self.multiply_accumulate = re.match(r"v(n?ml[as]|fn?m[as])\b", m) is not None
        self.fp = m.startswith("v") and not (self.words or self.load or self.store
                                             or m.startswith(("vmov", "vmrs", "vmsr")))


def register_words(operands):
    listed = re.search(r"\{([^}]*)\}", operands)
    words = 0
    for register in listed.group(1).split(",") if listed else []:
        register = register.strip()
        if m := REGISTER_RANGE.match(register):
            count = int(m.group(3)) - int(m.group(2)) + 1
        else:
            count = 1
        words += count * (2 if register.startswith("d") else 1)
    return words


def disassemble(objdump, elf):
    """({function: [(address, mnemonic, operands)]}, {address: Instruction})."""
    listing = subprocess.run([objdump, "-d", "-C", elf], check=True, capture_output=True, text=True).stdout
    functions, instructions, current = {}, {}, None
    for line in listing.splitlines():
        if m := FUNCTION.match(line):
            current = functions.setdefault(m.group(2), [])
        elif current is not None and (m := INSTRUCTION.match(line)):
            address = int(m.group(1), 16)
            instructions[address] = i = Instruction(address, m.group(2), m.group(3), m.group(4))
            current.append((address, i.mnemonic, m.group(4)))
    return functions, instructions


def return_address(functions, harness, callee):
    """The address after the harness's single bl to callee."""
    sites = [a for a, mnemonic, operands in functions[harness] if mnemonic == "bl" and f"<{callee}>" in operands]
    if len(sites) != 1:
        sys.exit(f"FAIL: {harness} calls {callee} from {len(sites)} sites, not one")
    return sites[0] + 4  # a Thumb bl is 32 bits


def check_calibration_listing(functions):
    for name, expected in CALIBRATION.items():
        found = [mnemonic for _, mnemonic, _ in functions.get(name, [])]
        if found != expected:
            sys.exit(f"FAIL: {name} is {found}, not the {expected} the calibration's count assumes")


TIMEOUT_S = 300  # the whole trace takes ~10 s; a hung image must not hang CI


def stop_hung_run(run, fifo, stopped):
    """Kills a QEMU that outlived TIMEOUT_S and, should it never have opened the
    trace, opens the FIFO for writing once so the reader's open() returns."""
    stopped.set()
    run.kill()
    try:
        os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))
    except OSError:
        pass


def trace(qemu, elf, calls):
    """Runs the image; returns its console lines and, per counted call in order, the
    callee and a Counter of (pc, next pc) over its instructions (one pair each).

    calls: {entry address: (callee, return address)}."""
    entries = {f"{a:08x}": (name, f"{r:08x}") for a, (name, r) in calls.items()}
    counted = []
    with tempfile.TemporaryDirectory() as tmp:
        fifo, console = os.path.join(tmp, "trace"), os.path.join(tmp, "console")
        os.mkfifo(fifo)
        with open(console, "w+") as out:
            run = subprocess.Popen(qemu + ["-singlestep", "-d", "exec,nochain", "-D", fifo, "-kernel", elf],
                                   stdout=out, stderr=subprocess.STDOUT)
            stopped = threading.Event()
            timer = threading.Timer(TIMEOUT_S, stop_hung_run, (run, fifo, stopped))
            timer.start()
            with open(fifo) as log:
                inside = None
                for line in log:
                    if not line.startswith("Trace"):
                        continue
                    i = line.index("[") + 10  # "[cs_base/pc/...": the pc's 8 hex digits
                    pc = line[i:i + 8]
                    if inside is None:
                        if pc in entries:
                            inside, back = entries[pc]
                            pairs, previous = collections.Counter(), pc
                        continue
                    pairs[previous, pc] += 1
                    previous = pc
                    if pc == back:
                        counted.append((inside, pairs))
                        inside = None
            status = run.wait()
            timer.cancel()
            out.seek(0)
            lines = out.read().splitlines()
    if stopped.is_set():
        sys.exit(f"FAIL: QEMU did not finish within {TIMEOUT_S} s")
    if status != 0 or "PASS" not in lines:
        sys.exit("FAIL: the image failed under QEMU (status %d):\n%s" % (status, "\n".join(lines)))
    return [l for l in lines if l.startswith("count ")], counted


def mix(instructions, pairs):
    """Shares of the instructions in pairs (summed over steps), per kind."""
    tally = collections.Counter()
    for (pc, after), n in pairs.items():
        i = instructions[int(pc, 16)]
        tally["all"] += n
        tally["memory"] += n * (i.load or i.store or i.words > 0)
        tally["taken"] += n * (int(after, 16) != i.next)
        tally["fp"] += n * i.fp
        tally["multiply_accumulate"] += n * i.multiply_accumulate
        tally["divide"] += n * i.divide
    return tally


def m4_cycles(instructions, pairs):
    """Cycles at zero wait states by the Cortex-M4 timings (TRM): 1 per instruction;
    single loads 2, 1 when a load/store follows (pipelined); single stores 1-2;
    load/store multiple 1+N; VMLA/VFMA and kin 3; VDIV/VSQRT 14; a taken branch
    or other write to pc 1+P, P 1-3. Returns (low, high)."""
    low = high = 0
    for (pc, after), n in pairs.items():
        i, a = instructions[int(pc, 16)], int(after, 16)
        successor = instructions.get(a)
        extra_low = extra_high = 13 * i.divide + 2 * i.multiply_accumulate + i.words
        if i.load:
            extra_high += 1
            extra_low += not (successor and (successor.load or successor.store))
        extra_high += i.store
        if a != i.next:
            extra_low, extra_high = extra_low + 1, extra_high + 3
        low += n * (1 + extra_low)
        high += n * (1 + extra_high)
    return low, high


def profile(functions, pairs, top):
    """The `top` functions that executed most of the instructions in pairs
    (their own, not their callees'): [(name, share)]."""
    starts = sorted((listing[0][0], name) for name, listing in functions.items() if listing)
    addresses = [a for a, _ in starts]
    own = collections.Counter()
    for (pc, _), n in pairs.items():
        own[starts[bisect.bisect_right(addresses, int(pc, 16)) - 1][1]] += n
    total = sum(own.values())
    return [(name, n / total) for name, n in own.most_common(top)]


def readable(name):
    """A demangled name without its template arguments, parameters and clone suffix."""
    depth, out = 0, []
    for c in name:
        if c in "<([":
            depth += 1
        elif c in ">)]":
            depth -= 1
        elif depth == 0:
            out.append(c)
    return "".join(out).strip().split(" ")[-1] or name


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--qemu", required=True, help="qemu-system-arm")
    parser.add_argument("--machine", required=True, help="the MPS2 board, e.g. mps2-an500")
    parser.add_argument("--objdump", required=True)
    parser.add_argument("--elf", required=True, help="step_instruction_count.elf")
    parser.add_argument("--entry", required=True, help="the step's C name, gsp_controller_step or _f")
    parser.add_argument("--legs-entry", help="the encoder-input step's C name, gsp_controller_step_legs or _f")
    parser.add_argument("--title", required=True, help="what is counted, e.g. 'double on Cortex-M7'")
    parser.add_argument("--part", required=True, help="the part the time is estimated for, e.g. STM32H743")
    parser.add_argument("--clock-mhz", type=float, required=True)
    parser.add_argument("--cpi", type=float, nargs=2, required=True, metavar=("LOW", "HIGH"),
                        help="cycles per instruction on that part, optimistic and pessimistic")
    parser.add_argument("--m4-timings", action="store_true", help="also print the Cortex-M4 timings' figure")
    parser.add_argument("--tick-us", type=float, default=1000)
    parser.add_argument("--profile", type=int, default=0, metavar="N",
                        help="also print each law's N functions that execute the most instructions (their own)")
    args = parser.parse_args()

    functions, instructions = disassemble(args.objdump, args.elf)
    check_calibration_listing(functions)
    calls = {}
    harnesses = [("gsp_count_calibration_call", "gsp_count_calibration"), ("gsp_count_step_call", args.entry)]
    if args.legs_entry:
        harnesses.append(("gsp_count_step_legs_call", args.legs_entry))
    for harness, callee in harnesses:
        calls[functions[callee][0][0]] = (callee, return_address(functions, harness, callee))
    qemu = [args.qemu, "-M", args.machine, "-nographic", "-monitor", "none", "-serial", "none",
            "-semihosting-config", "enable=on,target=native"]
    names, counted = trace(qemu, args.elf, calls)
    if len(names) != len(counted):
        sys.exit(f"FAIL: the image announced {len(names)} calls, the trace holds {len(counted)}")

    print(f"== instructions per controller step, {args.title} (QEMU {args.machine}, -singlestep -d exec trace)")
    calibration, laws = [], collections.defaultdict(list)  # law -> [(status, count, pairs)]
    for name, (_, pairs) in zip(names, counted):
        _, what, *rest = name.split()
        if what == "calibration":
            calibration.append((calibration_count(int(rest[0])), sum(pairs.values())))
        else:
            laws[what].append((int(rest[1]), sum(pairs.values()), pairs))
    failed = not calibration or any(e != c for e, c in calibration)
    print("calibration loop: %s instructions expected, %s counted: %s" % (
        " and ".join(str(e) for e, _ in calibration), " and ".join(str(c) for _, c in calibration),
        "FAIL" if failed else "ok"))

    hz = args.clock_mhz * 1e6
    for law, steps in laws.items():
        good = [(c, p) for s, c, p in steps if s == 0]
        refused = [c for s, c, _ in steps if s != 0]
        counts = [c for c, _ in good]
        pairs = sum((p for _, p in good), collections.Counter())
        t = mix(instructions, pairs)
        worst = max(c for _, c, _ in steps)
        low, high = (worst * cpi / hz * 1e6 for cpi in args.cpi)
        print(f"{law}: {len(good)} steps mean {sum(counts) / len(counts):.0f}, max {max(counts)} instructions"
              + (f"; {len(refused)} refused steps max {max(refused)}" if refused else ""))
        print(f"{law}: mix {t['memory'] / t['all']:.0%} loads/stores, {t['taken'] / t['all']:.0%} taken branches, "
              f"{t['fp'] / t['all']:.0%} FP arithmetic ({t['multiply_accumulate'] / t['all']:.0%} multiply-"
              f"accumulates), {t['divide'] / len(good):.0f} VDIV/VSQRT per step")
        if args.m4_timings:
            m4 = m4_cycles(instructions, pairs)
            print(f"{law}: Cortex-M4 instruction timings on this stream, zero wait states: "
                  f"{m4[0] / t['all']:.2f}-{m4[1] / t['all']:.2f} cycles per instruction")
        print(f"{law}: worst step at {args.clock_mhz:g} MHz ({args.part}), {args.cpi[0]:g}-{args.cpi[1]:g} cycles "
              f"per instruction: {low:.0f}-{high:.0f} us, {low / args.tick_us:.0%}-{high / args.tick_us:.0%} "
              f"of the {args.tick_us:g} us tick" + ("" if high <= args.tick_us else ": FAIL, over the tick"))
        failed |= high > args.tick_us
        if args.profile:
            print(f"{law}: most executed: " + ", ".join(
                f"{readable(name)} {share:.0%}" for name, share in profile(functions, pairs, args.profile)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
