#!/usr/bin/env bash
# Can a stiffer position loop buy back scenario 1's p99 under the paper's k2? The headline with
# (k1, k2) = (2.5 | 3, 6 | 6.5) (the headline: 2.07, 7.84), flown as run.sh flies its sets
# (fly.sh). Table: k12_grid.md.
set -euo pipefail
cd "$(dirname "$0")/../../.."
source results/sweep_wide/light/fly.sh
P=(k1_2.5_k2_6 k1_3_k2_6 k1_2.5_k2_6.5 k1_3_k2_6.5)
python - "${P[@]}" <<'PY'
import sys
import numpy as np
from tuning.gains_io import load_gains, save_gains
head = load_gains("results/tuning_no_rho/tuned_gains.yaml")
for name in sys.argv[1:]:
    _, k1, _, k2 = name.split("_")
    k = np.concatenate([[float(k1), float(k2)], np.asarray(head.k)[2:]])
    save_gains(f"results/sweep_wide/light/{name}/gains.yaml", head._replace(k=k),
               {"from": "results/tuning_no_rho/tuned_gains.yaml", "changed": f"k1 = {k1}, k2 = {k2}"})
PY
for v in "${P[@]}"; do light "$v"; spec "$v"; done
grid $D/k12_grid.md headline k2_back k2_6.5 "${P[@]}"
