"""Flight 2757 of results/sweep_seed1 (50 s): the bound-condition margins l_j − max ‖h_j e_j‖
of eqs (49, 65, 80), the largest tilt and divergence, for the paper's gains, the headline and
the headline with its DOB put back (gains.yaml here, from run.sh). Writes margins.txt here."""

from pathlib import Path

import jax
import numpy as np

from dobjax import metrics
from experiments import replay
from tuning.gains_io import load_gains

HERE = Path(__file__).parent
cfg, nominal, plant, key, gains = replay.sweep_flight(HERE.parents[1], 2757, 50.0)
gains = dict(gains, dob_back=load_gains(HERE / "gains.yaml"))
lines = []
for name, g in gains.items():
    stats, diverged = jax.jit(lambda g: metrics.flight_stats(cfg, nominal, plant, g, key))(g)
    fig = metrics.exact(stats, g, cfg.dt * cfg.log_every)
    margins = " / ".join(f"{m:.3f}" for m in np.asarray(fig["margins"]))
    lines.append(f"{name}: bound margins (49, 65, 80) {margins}; largest tilt "
                 f"{float(fig['max_tilt_deg']):.1f} deg; diverged {bool(diverged)}")
(HERE / "margins.txt").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
