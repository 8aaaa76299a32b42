"""Prototype, not kept (docs/candidates.md, "No single gain buys those divergences back"): one
boundary layer ε per switching channel instead of the one ε of the law, ε2 (velocity, eq 45 and
the compensators of eqs 46-48), ε4 (attitude rate, eq 63), ε6 (altitude and heading, eq 78).

Needs per_channel_eps.patch applied (`git apply`, then `Gains.eps` is a (3,) vector):

    python results/sensitivity/per_channel_eps/per_channel_eps.py GAINS.yaml SEEDS

Around GAINS.yaml (its ε copied into all three), each variant scales one channel's ε by 0.6 and
by 1.6, or one channel's l_i and ε_i together by 0.6, 1.6, 2.5 and 4: the switching term's
amplitude l_i changes and its slope l_i / ε_i inside the layer does not. They fly the sweep's
flights 0...SEEDS-1 of scenarios 1, 2 and 3 (50 s, sat law) with `experiments.sensitivity`'s
driver and table (ratios to the paper's gains on the same flights).
"""

import sys

from tuning.io import configure_jax

configure_jax()

import numpy as np  # noqa: E402

import dobjax.params as P  # noqa: E402
from dobjax import paper_gains  # noqa: E402
from experiments import sensitivity as S  # noqa: E402
from tuning.gains_io import resolve_gains  # noqa: E402

CHANNELS = ("velocity (l2, eps2)", "attitude rate (l4, eps4)", "altitude, heading (l6, eps6)")


def per_channel(g):
    return g._replace(eps=np.full(3, float(np.asarray(g.eps))))


def scaled(g, i: int, f: float, amplitude: bool):
    scale = np.ones(3)
    scale[i] = f
    out = g._replace(eps=np.asarray(g.eps) * scale)
    return out._replace(l=np.asarray(g.l) * scale) if amplitude else out


path, seeds = sys.argv[1], int(sys.argv[2])
P.GAIN_SHAPES["eps"] = ()  # gains files hold one ε
g = per_channel(resolve_gains(path, paper_gains()))
P.GAIN_SHAPES["eps"] = (3,)
sets = {"paper": per_channel(paper_gains()), "as given": g}
for i, name in enumerate(CHANNELS):
    sets |= {f"{name}: eps x{f:g}": scaled(g, i, f, False) for f in (0.6, 1.6)}
    sets |= {f"{name}: l and eps x{f:g}": scaled(g, i, f, True) for f in (0.6, 1.6, 2.5, 4)}
m1, m2, m3 = (S.fly(name, sets, seeds, 50.0) for name in ("scenario1", "scenario2", "scenario3"))
print(f"Around {path}; ratios to the paper's gains on the same {seeds} flights per scenario "
      "(50 s, sat law).\n")
print(S.table({k: S.row(k, m1, m2, m3) for k in sets if k != "paper"},
              int(np.sum(m3["paper"]["diverged"]))))
