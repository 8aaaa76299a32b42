"""The table of noise_paths.py's results (results.pkl) as markdown, on stdout. Scenario-1 and 2
ratios are to the paper's gains of the variant "as is"; scenario 3's columns count lost flights
and give the mean saturated time of the flights each set keeps."""
import pickle
from pathlib import Path

import numpy as np

from experiments import sensitivity as S

done = pickle.loads((Path(__file__).parent / "results.pkl").read_bytes())
base = done["as is"]
print("| variant | lost: paper / headline / chain × 1.3 | saturated time, same order "
      "| chain × 1.3: s1 late RMS mean / p99; chatter s1 / s2 (ratios to the paper's as is) |")
print("|---|---|---|---|")
for name, out in done.items():
    m = out["scenario3"]
    lost = " / ".join(str(int(np.sum(m[g]["diverged"]))) for g in ("paper", "head", "chain1.3"))
    sat = " / ".join(f"{np.mean(S._healthy(m[g], 'sat_frac')):.4f}"
                     for g in ("paper", "head", "chain1.3"))
    s1 = ""
    if "scenario1" in out:
        pair = {k: {"paper": base[k]["paper"], "chain1.3": out[k]["chain1.3"]}
                for k in ("scenario1", "scenario2")}
        r = S.row("chain1.3", pair["scenario1"], pair["scenario2"])
        s1 = (f"{r['rms_mean']:.3f} / {r['rms_p99']:.3f}; "
              f"{r['chatter_s1']:.2f} / {r['chatter_s2']:.2f}")
    print(f"| {name} | {lost} | {sat} | {s1} |")
