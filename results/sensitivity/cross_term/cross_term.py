"""Eq (56)'s cross term g2ᵀ z22 weighted by c (`Gains.cross`, docs/cross.md), with the actuator
lead (docs/lead.md), around the headline's H2–H4 chain. Flights 0…N−1 of the sweeps of
scenarios 1, 2 and 3 (50 s, sat law), every gain set on the same flights; ratios to the paper's
gains (which fly c = 1, no lead). Chattering per channel U2 / U3 / U4; scenario 3's figures on
the flights neither the set nor the paper's gains lost.

    python results/sensitivity/cross_term/cross_term.py N

With lead_roll_pitch.patch (beside this file) applied and LEAD_RP=1 in the environment, the lead
acts on the roll and pitch moments U2, U3 only (a prototype, not in the code).
"""
import sys

import numpy as np

from tuning.io import configure_jax

configure_jax()
from experiments.sensitivity import fly, scaled  # noqa: E402
from tuning.gains_io import load_gains  # noqa: E402

N = int(sys.argv[1])
head = load_gains("results/tuning/tuned_gains.yaml")
sets = {"paper": None, "headline": head}
for f in (1.3, 1.45, 1.6):
    for c in (1.0, 0.5):
        for L in (1.0, 1.5):
            if c == 1.0 and L == 1.0 and f != 1.45:
                continue
            sets[f"chain x{f:g}, c {c:g}, lead {L:g}"] = scaled(head, "a", slice(1, 4), f)._replace(
                cross=c, lead=L)
m = {s: fly(s, sets, N, 50.0) for s in ("scenario1", "scenario2", "scenario3")}
CH = ("chatter_U2", "chatter_U3", "chatter_U4")


def col(s, k, name, keep=None):
    """Per-flight `name` of set k in scenario s, on the flights `keep` (default: k's healthy)."""
    x = np.asarray(m[s][k][name])
    return x[~np.asarray(m[s][k]["diverged"], bool) if keep is None else keep]


def ratios(s, k, keep=None, names=CH):
    return [col(s, k, c, keep).mean() / col(s, "paper", c, keep).mean() for c in names]


def fmt(xs, digits=2):
    return " / ".join(f"{x:.{digits}f}" for x in xs)


print(f"{N} flights per scenario, 50 s, sat law; ratios to the paper's gains on the same flights")
print("| gains | s1 late RMS mean / p99 | s1 chatter U2/U3/U4 | s2 chatter U2/U3/U4 | s1+s2 lost "
      "| s3 lost (paper's) | s3 late RMS | s3 chatter U2/U3/U4 | s3 saturated time | s3 tilt p95 |")
print("|" + "---|" * 10)
for k in list(sets)[1:]:
    x, y = col("scenario1", k, "rms_pos_m"), col("scenario1", "paper", "rms_pos_m")
    s1 = (x.mean() / y.mean(), np.percentile(x, 99) / np.percentile(y, 99))
    both = ~(np.asarray(m["scenario3"][k]["diverged"], bool)
             | np.asarray(m["scenario3"]["paper"]["diverged"], bool))
    sat = [col("scenario3", g, "sat_frac", both).mean() for g in (k, "paper")]
    tilt = [np.percentile(col("scenario3", g, "max_tilt_deg", both), 95) for g in (k, "paper")]
    lost = [int(np.sum(m[s][g]["diverged"])) for s, g in
            (("scenario1", k), ("scenario2", k), ("scenario3", k), ("scenario3", "paper"))]
    print(f"| {k} | {fmt(s1, 3)} | {fmt(ratios('scenario1', k))} | {fmt(ratios('scenario2', k))} "
          f"| {lost[0] + lost[1]} | {lost[2]} ({lost[3]}) | "
          f"{ratios('scenario3', k, both, ('rms_pos_m',))[0]:.3f} | "
          f"{fmt(ratios('scenario3', k, both))} | {sat[0]:.3f} ({sat[1]:.3f}) | "
          f"{tilt[0]:.1f} ({tilt[1]:.1f}) |", flush=True)
