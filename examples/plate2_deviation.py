#!/usr/bin/env python3
"""A short simulation of the dual stage at sea and plate 2's deviation from its
world goal, per axis, drawn with matplotlib into a PNG.

    PYTHONPATH=build/python python3 examples/plate2_deviation.py plate2.png --duration 10

Needs the gsp module (built by CMake into <build>/python, installed by
tools/bootstrap.sh) and Debian's python3-matplotlib; draws without a display
(Agg)."""
import argparse

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import gsp  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("png", help="the figure to write")
    parser.add_argument("--duration", type=float, default=10, help="simulated time (s)")
    parser.add_argument("--run", default="computed-torque", choices=["paper-decoupled", "paper", "computed-torque"])
    parser.add_argument("--sea-state", type=int, default=6)
    args = parser.parse_args()

    result = gsp.simulate(duration=args.duration, runs=[args.run], sea_state=args.sea_state)
    run = result["runs"][args.run]
    series = run["series"]
    goal = result["goal"].copy()
    goal[3:] = np.radians(goal[3:])  # the goal's angles are given in degrees
    deviation = series["p2_world"] - goal
    t = series["t"]

    figure, (translation, rotation) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for k, axis in enumerate("xyz"):
        translation.plot(t, deviation[:, k] * 1e6, label=axis)
    for k, axis in enumerate(["alpha", "beta", "gamma"]):
        rotation.plot(t, np.degrees(deviation[:, 3 + k]) * 1e3, label=axis)
    translation.set_ylabel("position (um)")
    rotation.set_ylabel("angle (mdeg)")
    rotation.set_xlabel("t (s)")
    for ax in (translation, rotation):
        ax.legend(loc="upper right")
        ax.grid(True, alpha=0.3)
    reference = result["reference"]
    figure.suptitle(f"plate 2's deviation from its goal: {run['label']}\n"
                    f"sea state {args.sea_state}, {t[-1]:g} s, plate 1's reference x {reference['translation_scale']:.4g}",
                    fontsize=10)
    figure.tight_layout()
    figure.savefig(args.png, dpi=100)

    stage2 = run["metrics"]["stage2"]
    print(f"{run['label']}: {run['outcome']}; plate 2 within {stage2['max_position_error_m'] * 1e6:.3f} um and "
          f"{np.degrees(stage2['max_orientation_error_rad']) * 1e3:.4f} mdeg of its goal over {t[-1]:g} s")
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
