"""Flight 2757 of results/sweep_seed1 (50 s) with the headline's gains, one group of them at a time
put back to the paper's (or an option off): where does the headline's ring at 49.8 s come from?
Prints, and writes to swaps.txt beside this file, each set's largest tilt and its bound-condition
margins l_j − max ‖h_j e_j‖ of eqs (49, 65, 80) (negative: the condition fails); then whether each
set keeps the flight to 60 s."""

from pathlib import Path

import jax
import numpy as np

from dobjax import metrics
from experiments import replay

HERE = Path(__file__).parent
cfg, nominal, plant, key, gains = replay.sweep_flight(HERE.parent, 2757, 50.0)
paper, head = gains["paper"], gains["tuned_gains"]
Z, Z_RATE = 4, 5  # z in L_d and dlead (x, y, roll, pitch, z, yaw); k5, k6: z and its rate


def on_z(values, value, i=Z):
    """`values` (6,) with entry i (default the z channel) set to `value`."""
    return np.where(np.arange(6) == i, value, values)


no_dlead = head._replace(dlead=np.zeros_like(head.dlead))
variants = {"paper": paper, "headline": head,
            "headline, no lead on d-hat (dlead = 0)": no_dlead,
            "headline, no lead on d-hat in z": head._replace(dlead=on_z(head.dlead, 0.0)),
            **{f"headline, {f}x its lead on d-hat in z": head._replace(
                dlead=on_z(head.dlead, f * head.dlead[Z])) for f in (0.25, 0.5)},
            **{f"headline, no lead on d-hat in z, L_d in z {v:g}/s": head._replace(
                dlead=on_z(head.dlead, 0.0), Ld=on_z(head.Ld, v)) for v in (10.0, 15.0)},
            "headline, no lead on d-hat in z, k5 = 3 (z and yaw)": head._replace(
                dlead=on_z(head.dlead, 0.0), k=on_z(head.k, 3.0)),
            "headline, no lead on d-hat in z, k5 = 3, k6 = 5 (z and yaw rates)": head._replace(
                dlead=on_z(head.dlead, 0.0), k=on_z(on_z(head.k, 3.0), 5.0, Z_RATE)),
            "headline, the paper's L_d in z": head._replace(Ld=on_z(head.Ld, paper.Ld[Z])),
            "headline, no actuator lead (lead = 1)": head._replace(lead=np.ones_like(head.lead)),
            "headline, eq (56)'s cross weight 1": head._replace(cross=1.0),
            **{f"headline with the paper's {f}": head._replace(**{f: getattr(paper, f)})
               for f in ("k", "l", "Ld", "a", "eps")},
            "headline with the paper's Ld and dlead = 0": no_dlead._replace(Ld=paper.Ld)}
fly = jax.jit(lambda g: metrics.flight_stats(cfg, nominal, plant, g, key))
lines = []
for name, g in variants.items():
    stats, diverged = fly(g)
    fig = metrics.exact(stats, g, cfg.dt * cfg.log_every)
    margins = " / ".join(f"{m:.3f}" for m in np.asarray(fig["margins"]))
    lines.append(f"{name}: largest tilt {float(fig['max_tilt_deg']):.1f} deg; bound margins "
                 f"{margins}" + ("; diverged" if diverged else ""))
# Flown on to 60 s: does any set keep the flight?
cfg60 = replay.sweep_flight(HERE.parent, 2757, 60.0)[0]
lost60 = jax.jit(lambda g: metrics.flight_stats(cfg60, nominal, plant, g, key)[1])
lines += [f"over 60 s, {name}: " + ("lost" if lost60(g) else "kept")
          for name, g in variants.items()]
(HERE / "swaps.txt").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
