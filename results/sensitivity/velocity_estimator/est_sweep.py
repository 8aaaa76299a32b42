"""A velocity estimator between the sensors and the law (a prototype, estimator_prototype.patch
beside this file; not in the code), with the headline's H2-H4 chain scaled, eq (56)'s cross
weight c and the actuator lead L. Flights 0...N-1 of the sweeps of scenarios 1, 2 and 3 (50 s, sat
law), ratios to the paper's gains (no estimator) on the same flights, each set judged by the gate's
checks and issue 9's targets (`experiments.frontier.judge`).

    python results/sensitivity/velocity_estimator/est_sweep.py N F,C,L,K ...

Each F,C,L,K flies the headline with the chain x F, cross c = C, lead L and estimator gain K [1/s]
(`Gains.est` in the patch; 0: off). The patch's switches: EST_DOB=raw keeps the DOB on the raw
measurement (else it runs on the estimate), EST_R=r estimates the body rates too at gain r K,
EST_U=hat predicts with the lead's motor model instead of the command, LEAD_RP=1 leads U2, U3 only.
"""

import sys

from tuning.io import configure_jax

configure_jax()
from dobjax import scenarios  # noqa: E402
from experiments.frontier import SCENARIOS, judge, table  # noqa: E402
from experiments.sensitivity import fly, scaled  # noqa: E402
from tuning.gains_io import load_gains  # noqa: E402

N = int(sys.argv[1])
head = load_gains("results/tuning/tuned_gains.yaml")
sets = {"paper": None, "headline": head}
for spec in sys.argv[2:]:
    f, c, L, k = (float(x) for x in spec.split(","))
    sets[f"chain x{f:g}, c {c:g}, L {L:g}, K {k:g}"] = scaled(head, "a", slice(1, 4), f)._replace(
        cross=c, lead=L, est=k)
m = {s: fly(s, sets, N, 50.0) for s in SCENARIOS}
cfgs = {s: scenarios.get(s, horizon=50.0, disc="sat")[0] for s in SCENARIOS}
print(f"{N} flights per scenario, 50 s, sat law; ratios to the paper's gains on the same flights")
print(table({k: judge(k, m, cfgs) for k in list(sets)[1:]}))
