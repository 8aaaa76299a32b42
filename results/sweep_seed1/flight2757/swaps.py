"""Flight 2757 of results/sweep_seed1 (50 s) with the headline's gains, one group of them at a time
put back to the paper's (or an option off): where does the headline's ring at 49.8 s come from?
Writes swaps.txt beside this file."""

from pathlib import Path

import numpy as np

from experiments import replay
from experiments.tune_robust import fly

HERE = Path(__file__).parent
cfg, nominal, plant, key, gains = replay.sweep_flight(HERE.parent, 2757, 50.0)
paper, head = gains["paper"], gains["tuned_gains"]
no_dlead = head._replace(dlead=np.zeros_like(head.dlead))
variants = {"paper": paper, "headline": head,
            "headline, no lead on d-hat (dlead = 0)": no_dlead,
            "headline, no actuator lead (lead = 1)": head._replace(lead=np.ones_like(head.lead)),
            "headline, eq (56)'s cross weight 1": head._replace(cross=1.0),
            **{f"headline with the paper's {f}": head._replace(**{f: getattr(paper, f)})
               for f in ("k", "l", "Ld", "a", "eps")},
            "headline with the paper's Ld and dlead = 0": no_dlead._replace(Ld=paper.Ld)}
lines = [f"{name}: largest tilt {s['max_tilt_deg']:.1f} deg at {s['at_s']:.2f} s"
         + ("; diverged" if s["diverged"] else "")
         for name, s in ((n, replay.summary(t))
                         for n, t in fly(cfg, nominal, plant, key, variants).items())]
(HERE / "swaps.txt").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
