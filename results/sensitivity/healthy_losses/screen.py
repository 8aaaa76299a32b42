"""Gain sets on scenario-3 flights with every rotor healthy, and on the gate's scenario-3 flights.

    python results/sensitivity/healthy_losses/screen.py NAME=GAINS.yaml ... [--s2] [--s1 N]

Every set flies beside the paper's gains, on the same draws and turbulence (flights 0…511 of base
seed 0, the gate's validation flights, sat law, 25 s): `s3h` with the failed rotor's effectiveness
at 1 (`--vary lam=uniform:1,1`: no rotor fails), `s3f` with the failure onset redrawn in
10–20.5 s, as the gate flies them. `--s2` adds scenario 2 (its lag-pole range, 25 s), `--s1 N`
scenario 1's sweep flights 0…N−1 at 50 s. Per set: flights lost (those only it lost, those only
the paper's lost), late RMS error mean and p99 and chattering U2 / U3 / U4 on the flights
neither lost as ratios to the paper's, p95 tilt, saturated time and, in s3f, the flights kept
whose late RMS heading error passes 10°.
"""

import sys
import time

import numpy as np

from experiments.sensitivity import fly
from tuning.gains_io import load_gains


def report(tag, metrics):
    p = metrics["paper"]
    lost_p = np.asarray(p["diverged"])
    for name, m in metrics.items():
        lost = np.asarray(m["diverged"])
        keep = ~lost & ~lost_p
        e, ep = (np.asarray(x["rms_pos_m"])[keep] for x in (m, p))
        chat = [np.asarray(m[c])[keep].mean() / np.asarray(p[c])[keep].mean()
                for c in ("chatter_U2", "chatter_U3", "chatter_U4")]
        spin = int((np.asarray(m["rms_psi_deg"])[~lost] > 10).sum())
        print(f"{tag} {name:12s} lost {lost.sum():4d} (only it {(lost & ~lost_p).sum():3d}, "
              f"only paper {(lost_p & ~lost).sum():3d})  late RMS {e.mean() / ep.mean():.3f} / "
              f"{np.percentile(e, 99) / np.percentile(ep, 99):.3f}x  chattering "
              + " / ".join(f"{c:.2f}" for c in chat)
              + f"x  tilt p95 {np.percentile(np.asarray(m['max_tilt_deg'])[keep], 95):.1f}  "
              f"saturated {np.asarray(m['sat_frac'])[keep].mean():.4f}  heading > 10° {spin}",
              flush=True)


def main(argv):
    s1 = int(argv[argv.index("--s1") + 1]) if "--s1" in argv else 0
    pairs = [a for a in argv if "=" in a]
    sets = {"paper": None} | {name: load_gains(path)
                              for name, path in (a.split("=", 1) for a in pairs)}
    t0 = time.time()
    report("s3h", fly("scenario3", sets, 512, 25.0, vary=["lam=uniform:1,1"]))
    report("s3f", fly("scenario3", sets, 512, 25.0, vary=["t_fail=uniform:10,20.5"]))
    if "--s2" in argv:
        report("s2 ", fly("scenario2", sets, 512, 25.0))
    if s1:
        report("s1 ", fly("scenario1", sets, s1, 50.0))
    print(f"{time.time() - t0:.0f} s", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
