"""Scenario 3's late RMS error with one sensor noisy at a time, and with no turbulence and no
rotor failure, for the paper's and the headline's gains on the same flights.

Each row flies the default spec's plants (mass, inertia, drag, lag pole, rotor limit and noise
scale drawn as in the sweep), with the Dryden turbulence off (W6 = 0) and every rotor healthy
(λ = 1), and `Params.noise_std` kept on the named sensors only. What is left is what the sensors
alone cost: the 0.5× target of the sweep sits against it. Run from the repository root:

    python results/noise_floor/channels.py [--seeds 128] > results/noise_floor/channels.md
"""

from __future__ import annotations

import argparse

import numpy as np

from dobjax.params import Params
from experiments import sensitivity
from tuning.gains_io import load_gains
from tuning.io import configure_jax

ROWS = {"none": (0, 0, 0, 0), "all four": (1, 1, 1, 1), "position": (1, 0, 0, 0),
        "velocity": (0, 1, 0, 0), "attitude": (0, 0, 1, 0), "body rates": (0, 0, 0, 1)}
QUIET = ["W6=uniform:0,0", "lam=uniform:1,1"]  # no turbulence, no rotor loss


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=128)
    ap.add_argument("--horizon", type=float, default=25.0)
    ap.add_argument("--gains", default="results/tuning/tuned_gains.yaml")
    args = ap.parse_args(argv)
    configure_jax()
    sets = {"paper": None, "headline": load_gains(args.gains)}
    std = np.asarray(Params().noise_std)
    print(f"scenario 3, {args.seeds} flights, {args.horizon:g} s, late window from "
          f"{sensitivity.SETTLE:g} s; {' '.join(QUIET)}; sensors σ = {std.tolist()} (position m, "
          "velocity m/s, attitude rad, rates rad/s) × the spec's noise scale\n")
    print("| sensors noisy | paper: lost; late RMS mean / p99 [mm] (xy, z), flights neither lost "
          "| headline | ratio (mean) |")
    print("|---|---|---|---|")
    for label, mask in ROWS.items():
        m = sensitivity.fly("scenario3", sets, args.seeds, args.horizon, vary=QUIET,
                            noise_std=std * np.asarray(mask, float))
        ok = ~np.any([np.asarray(m[name]["diverged"], bool) for name in sets], axis=0)
        cells, means = [], []
        for name in sets:
            lost = int(np.sum(m[name]["diverged"]))
            pos, xy, z = (1e3 * np.asarray(m[name][c])[ok] for c in ("rms_pos_m", "rms_xy_m",
                                                                     "rms_z_m"))
            cells.append(f"{lost}; {pos.mean():.2f} / {np.percentile(pos, 99):.2f} "
                         f"({xy.mean():.2f}, {z.mean():.2f})")
            means.append(pos.mean())
        print(f"| {label} | {cells[0]} | {cells[1]} | {means[1] / means[0]:.2f} |", flush=True)


if __name__ == "__main__":
    main()
