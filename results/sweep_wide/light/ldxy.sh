#!/usr/bin/env bash
# Does a faster x, y DOB buy back scenario 1's p99 under the paper's k2? The headline with k2 = 6
# (k2_back) and its x, y DOB gains L_d1, L_d2 x 1.5 and x 2 (the lead on d-hat kept at
# tau = 1/L_d), on the README's sweep flights 0-511 of scenario 1 (fly.sh's `spec` flights).
# Table: ldxy.md.
set -euo pipefail
cd "$(dirname "$0")/../../.."
source results/sweep_wide/light/fly.sh
python - <<'PY'
import numpy as np
from tuning.gains_io import load_gains, save_gains
D = "results/sweep_wide/light"
g = load_gains(f"{D}/k2_back/gains.yaml")
for f in (1.5, 2.0):
    Ld = np.asarray(g.Ld, float).copy()
    Ld[:2] *= f
    dlead = np.asarray(g.dlead, float).copy()
    dlead[:2] = 1 / Ld[:2]
    save_gains(f"{D}/k2_6_ldxy{f}/gains.yaml", g._replace(Ld=Ld, dlead=dlead),
               {"from": f"{D}/k2_back/gains.yaml",
                "changed": f"Ld1, Ld2 x {f}, dlead1, dlead2 = 1/Ld"})
PY
for v in k2_6_ldxy1.5 k2_6_ldxy2.0; do
  python -m tuning.sweep --gains paper --compare $D/$v/gains.yaml --scenario scenario1 --seeds 512 \
      --horizon 50 --no-figures --quiet --out $D/$v/spec_scenario1
done
table $D/ldxy.md spec_scenario1 k2_back k2_6_ldxy1.5 k2_6_ldxy2.0
