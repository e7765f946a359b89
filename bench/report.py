#!/usr/bin/env python3
"""Prints the benchmark tables of the README from Google Benchmark JSON files.

Usage: report.py DIR  (reads DIR/*.json written with --benchmark_out).
Medians of the repetitions. Ratios first: each .../generated against its
.../baseline, each kernel/<name>/packed against kernel/<name>; then the
issue's targets; then every benchmark with its allocations and operations.
"""
import glob
import json
import os
import platform
import sys

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}

# name -> (target in ns, what it is)
TARGETS = {
    "controller_step/paper_pd/both_stages": (1e3, "paper's law, one step, both stages"),
    "coupled_forward_dynamics/generated": (5e3, "coupled dual-stage forward dynamics"),
    "main_job_60s/paper_pd_coupled/iterations:1": (0.5e9, "60 s main-job run, paper's law"),
    "main_job_60s/computed_torque_coupled/iterations:1": (0.5e9, "60 s main-job run, computed torque"),
}


def medians(directory):
    rows, context = {}, None
    for path in sorted(glob.glob(os.path.join(directory, "*.json"))):
        with open(path) as f:
            data = json.load(f)
        context = context or data.get("context", {})
        for b in data["benchmarks"]:
            if b.get("aggregate_name", "median") != "median":
                continue
            rows[b.get("run_name", b["name"])] = b
    return rows, context or {}


def ns(b):
    return b["real_time"] * UNIT_NS[b["time_unit"]]


def fmt_time(t_ns):
    us = t_ns / 1e3
    if us >= 1e4:
        return f"{us / 1e3:.1f} ms"
    if us >= 10:
        return f"{us:.1f} us"
    return f"{us:.3f} us"


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            info = f.read()
    except OSError:
        return platform.processor() or "unknown CPU"
    model = next((l.split(":", 1)[1].strip() for l in info.splitlines() if l.startswith("model name")), "unknown CPU")
    flags = next((l.split(":", 1)[1].split() for l in info.splitlines() if l.startswith("flags")), [])
    simd = "AVX-512" if "avx512f" in flags else "AVX2" if "avx2" in flags else "SSE2"
    return f"{model}, {simd}"


# (what, numerator, denominator or a callable of the rows, the most the ratio
# may be or the least for a speed-up): the speed targets users wait on.
FD = "coupled_forward_dynamics/generated"
CT_RUN = "main_job_60s/computed_torque_coupled/iterations:1"
PAPER_RUN = "main_job_60s/paper_pd_coupled/iterations:1"
PAPER_STEP = "controller_step/paper_pd/both_stages"
CT_STEP = "controller_step/computed_torque/both_stages"


def run_parts(step):
    """A 60 s run's 240,000 forward evaluations (RK4 at 1 ms) and 60,000 steps."""
    return lambda rows: 240000 * ns(rows[FD]) + 60000 * ns(rows[step])


WAITS = [
    ("MuJoCo's mj_forward vs gsp's coupled forward dynamics (speed-up)",
     "peers/mj_forward/defaults", "peers/gsp_coupled_forward_dynamics", ">=", 30),
    ("the paper's step vs one coupled forward dynamics", PAPER_STEP, FD, "<=", 0.5),
    ("computed torque's step vs one coupled forward dynamics", CT_STEP, FD, "<=", 1.0),
    ("the main job's plan (sea state's cap, fitted) vs a 60 s run streaming it",
     "main_job_60s/plan_reference_sea_state/iterations:1", "main_job_60s/computed_torque_coupled_streamed/iterations:1",
     "<=", 0.05),
    ("the main job's plan held for several runs vs a 60 s run",
     "main_job_60s/plan_reference_sea_state_held/iterations:1", CT_RUN, "<=", 0.05),
    ("a plan fitted without a cap (30 halvings, 2 % back-off, the limit above) vs a 60 s run",
     "main_job_60s/plan_reference/iterations:1", CT_RUN, "<=", 0.05),
    ("an operability case vs its scenario as a plain run",
     "operability/case_60s_workable/iterations:2", "operability/case_60s_as_a_plain_run/iterations:2", "<=", 1.2),
    ("a 60 s computed-torque run vs its forward evaluations and steps", CT_RUN, run_parts(CT_STEP), "<=", 1.25),
    ("a 60 s paper's-law run vs its forward evaluations and steps", PAPER_RUN, run_parts(PAPER_STEP), "<=", 1.25),
]


def print_where_users_wait(rows):
    print("\n| ratio | measured | target | met |")
    print("|---|---|---|---|")
    for what, top, bottom, sense, target in WAITS:
        try:
            t = ns(rows[top])
            b = bottom(rows) if callable(bottom) else ns(rows[bottom])
        except KeyError:
            continue  # not in this run (bench_peers needs MuJoCo)
        r = t / b
        met = r >= target if sense == ">=" else r <= target
        print(f"| {what} | {r:.3g} ({fmt_time(t)} / {fmt_time(b)}) | {sense} {target:g} | {'yes' if met else 'no'} |")


def main():
    rows, context = medians(sys.argv[1] if len(sys.argv) > 1 else ".")
    print(f"Machine: {cpu_model()}; {context.get('num_cpus', '?')} CPUs at {context.get('mhz_per_cpu', '?')} MHz; "
          f"one core per benchmark; medians of {context.get('repetitions', 5)} repetitions "
          f"(Debian's Google Benchmark library is itself a debug build; the code measured is Release).\n")

    print("| ratio | generated | reference | speed-up |")
    print("|---|---|---|---|")
    for name, b in rows.items():
        if name.endswith("/generated"):
            base = rows.get(name[: -len("generated")] + "baseline")
            if base:
                print(f"| {name[: -len('/generated')]}: generated vs baseline | {fmt_time(ns(b))} | "
                      f"{fmt_time(ns(base))} | {ns(base) / ns(b):.0f}x |")
    for name, b in rows.items():
        ideal = rows.get(name.replace("/driven", "/generated").replace("_driven", ""))
        if ("/driven" in name or name.endswith("_driven/iterations:1")) and ideal:
            print(f"| {name}: with the leg drives vs ideal legs | {fmt_time(ns(b))} | {fmt_time(ns(ideal))} | "
                  f"{ns(b) / ns(ideal):.2f}x the time |")
    for regressor, model in (("task_regressor", "task_space"), ("moving_task_regressor", "moving_task_space")):
        b, m = rows.get("kernel/" + regressor), rows.get("kernel/" + model)
        if b and m:
            print(f"| {regressor}: the regressor vs its stage's reduced model ({model}) | {fmt_time(ns(b))} | "
                  f"{fmt_time(ns(m))} | {ns(b) / ns(m):.2f}x the time |")
    for name, b in rows.items():
        if name.startswith("kernel/") and name.endswith("/packed"):
            scalar = rows.get(name[: -len("/packed")])
            if scalar:
                print(f"| {name[len('kernel/'): -len('/packed')]}: SIMD across legs vs scalar | {fmt_time(ns(b))} | "
                      f"{fmt_time(ns(scalar))} | {ns(scalar) / ns(b):.2f}x |")

    print("\n| target | measured | target | met |")
    print("|---|---|---|---|")
    for name, (target, what) in TARGETS.items():
        if name in rows:
            t = ns(rows[name])
            print(f"| {what} | {fmt_time(t)} | {fmt_time(target)} | {'yes' if t <= target else 'no'} |")

    print_where_users_wait(rows)

    print("\n| benchmark | median | allocs/call | notes |")
    print("|---|---|---|---|")
    for name, b in rows.items():
        allocs = b.get("allocs/call")
        notes = []
        if "operations" in b:
            notes.append(f"{int(b['operations'])} ops, {b['Gop'] :.2f} ops/ns")
        if "newton_iterations" in b:
            notes.append(f"{int(b['newton_iterations'])} Newton iterations")
        print(f"| {name} | {fmt_time(ns(b))} | {'' if allocs is None else f'{allocs:g}'} | {'; '.join(notes)} |")


if __name__ == "__main__":
    main()
