"""Scenario 3's chattering and late RMS error by sensor channel: each noise block alone, each
left out, and none, on the nominal plant (failure at 30 s, W6 = 20 m/s), sat law.

    python results/sensitivity/cross_term/noise_paths.py N T C [C ...]

N flights of T s per cell; every gain set flies with eq (56)'s cross term weighted by C
(`Gains.cross`, docs/cross.md), one table per C. Chattering: mean over the flights no set lost.
"""
import sys

import jax
import jax.numpy as jnp
import numpy as np

from tuning.io import configure_jax

configure_jax()
from dobjax import metrics, scenarios  # noqa: E402
from tuning.gains_io import load_gains  # noqa: E402

N, T, CROSS = int(sys.argv[1]), float(sys.argv[2]), [float(c) for c in sys.argv[3:]]
cfg, params, paper = scenarios.scenario3(horizon=T)
SETS = {"paper": paper, "headline": load_gains("results/tuning/tuned_gains.yaml"),
        "chain x1.45, lead 1.5": load_gains("results/sensitivity/headline_chain1.45_lead1.5.yaml")}
keys = jax.random.split(jax.random.PRNGKey(7), N)


@jax.jit
def fly(p, g):
    stats, div = jax.vmap(lambda k: metrics.flight_stats(cfg, p, p, g, k))(keys)
    return metrics.exact(stats, g, cfg.dt * cfg.log_every), div


base = np.asarray(params.noise_std)
variants = {"all (the spec)": base, "none": 0 * base}
for i, name in enumerate(["position", "velocity", "angles", "rates"]):
    alone = np.zeros(4)
    alone[i] = base[i]
    variants[f"{name} only"] = alone
    variants[f"all but {name}"] = np.where(np.arange(4) == i, 0.0, base)
for c in CROSS:
    res = {(v, g): jax.tree.map(np.asarray, fly(params._replace(noise_std=jnp.asarray(std)),
                                                gains._replace(cross=c)))
           for v, std in variants.items() for g, gains in SETS.items()}
    print(f"\nscenario 3, nominal plant, {N} flights of {T:g} s, sat law, cross weight c = {c:g}; "
          "cells: diverged; chattering U2 / U3 / U4 [N m/s]; late RMS [mm]\n")
    print("| sensor noise | " + " | ".join(SETS) + " |\n|---|" + "---|" * len(SETS))
    for v in variants:
        ok = ~np.any([res[v, g][1] for g in SETS], axis=0)
        cells = []
        for g in SETS:
            m, d = res[v, g]
            ch = " / ".join(f"{np.mean(m[f'chatter_U{j}'][ok]):.2f}" for j in (2, 3, 4))
            cells.append(f"{int(d.sum())}; {ch}; {1e3 * np.mean(m['rms_pos_m'][ok]):.2f}")
        print(f"| {v} | " + " | ".join(cells) + " |", flush=True)
