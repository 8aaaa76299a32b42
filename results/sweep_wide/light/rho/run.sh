#!/usr/bin/env bash
# The headline with the thrust-effectiveness estimate on (rho_w = 0.5, 1, 2 and 4 rad/s,
# docs/effectiveness.md), flown as ../run.sh flies its sets (../fly.sh: the light airframes of
# scenarios 2 and 3, and the README's flights 0-511 of scenarios 1 and 3 within the spec).
# Table: table.md. A set already flown (its last sweep there) is not flown again.
set -euo pipefail
cd "$(dirname "$0")/../../../.."
source results/sweep_wide/light/fly.sh
P=(rho_0.5 rho_1 rho_2 rho_4)
python - "${P[@]}" <<'PY'
import sys
from tuning.gains_io import load_gains, save_gains
head = load_gains("results/tuning_no_rho/tuned_gains.yaml")
for name in sys.argv[1:]:
    w = float(name.split("_")[1])
    save_gains(f"results/sweep_wide/light/{name}/gains.yaml", head._replace(rho_w=w),
               {"from": "results/tuning_no_rho/tuned_gains.yaml", "changed": f"rho_w = {w}"})
PY
for v in "${P[@]}"; do
  [ -f $D/$v/spec_scenario3/flights.csv ] || { light "$v"; spec "$v"; }
done
grid $D/rho/table.md headline k2_back "${P[@]}"
