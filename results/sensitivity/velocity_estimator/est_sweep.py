"""A velocity estimator between the sensors and the law (a prototype, estimator_prototype.patch
beside this file; not in the code), with the headline's H2-H4 chain scaled, eq (56)'s cross
weight c and the actuator lead L. Flights 0...N-1 of the sweeps of scenarios 1, 2 and 3 (50 s, sat
law), ratios to the paper's gains (no estimator) on the same flights, as ../cross_term/cross_term.py.

    python results/sensitivity/velocity_estimator/est_sweep.py N F,C,L,K ...

Each F,C,L,K flies the headline with the chain x F, cross c = C, lead L and estimator gain K [1/s]
(`Gains.est` in the patch; 0: off). The patch's switches: EST_DOB=raw keeps the DOB on the raw
measurement (else it runs on the estimate), EST_R=r estimates the body rates too at gain r K,
EST_U=hat predicts with the lead's motor model instead of the command, LEAD_RP=1 leads U2, U3 only.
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
for spec in sys.argv[2:]:
    f, c, L, k = (float(x) for x in spec.split(","))
    sets[f"chain x{f:g}, c {c:g}, lead {L:g}, est {k:g}"] = scaled(head, "a", slice(1, 4), f)._replace(
        cross=c, lead=L, est=k)
m = {s: fly(s, sets, N, 50.0) for s in ("scenario1", "scenario2", "scenario3")}
CH = ("chatter_U2", "chatter_U3", "chatter_U4")
def col(s, k, name, keep=None):
    x = np.asarray(m[s][k][name])
    return x[~np.asarray(m[s][k]["diverged"], bool) if keep is None else keep]
def ratios(s, k, keep=None, names=CH):
    return [col(s, k, c, keep).mean() / col(s, "paper", c, keep).mean() for c in names]
def fmt(xs, digits=2):
    return " / ".join(f"{x:.{digits}f}" for x in xs)
print(f"{N} flights per scenario, 50 s, sat law; ratios to the paper's gains on the same flights")
print("| gains | s1 late RMS mean / p99 | s1 xy | s1 chatter | s2 chatter | s1+s2 lost | s3 lost (paper's) | s3 late RMS | s3 chatter | s3 sat time | s3 tilt p95/max |")
print("|" + "---|" * 11)
for k in list(sets)[1:]:
    x, y = col("scenario1", k, "rms_pos_m"), col("scenario1", "paper", "rms_pos_m")
    xy = col("scenario1", k, "rms_xy_m").mean() / col("scenario1", "paper", "rms_xy_m").mean()
    s1 = (x.mean() / y.mean(), np.percentile(x, 99) / np.percentile(y, 99))
    both = ~(np.asarray(m["scenario3"][k]["diverged"], bool) | np.asarray(m["scenario3"]["paper"]["diverged"], bool))
    sat = [col("scenario3", g, "sat_frac", both).mean() for g in (k, "paper")]
    tilt = col("scenario3", k, "max_tilt_deg", both)
    lost = sum(int(np.sum(m[s][k]["diverged"])) for s in ("scenario1", "scenario2"))
    r3 = col("scenario3", k, "rms_pos_m", both).mean() / col("scenario3", "paper", "rms_pos_m", both).mean()
    print(f"| {k} | {fmt(s1, 3)} | {xy:.3f} | {fmt(ratios('scenario1', k))} | {fmt(ratios('scenario2', k))} | {lost} "
          f"| {int(np.sum(m['scenario3'][k]['diverged']))} ({int(np.sum(m['scenario3']['paper']['diverged']))}) "
          f"| {r3:.3f} | {fmt(ratios('scenario3', k, both))} | {sat[0]:.3f} ({sat[1]:.3f}) | {np.percentile(tilt, 95):.1f} / {tilt.max():.1f} |", flush=True)
