#!/usr/bin/env bash
# The headline with the thrust's effectiveness estimate on at rho_w = 2 rad/s
# (docs/effectiveness.md; results/sweep_wide/light/rho/ chose the rate), every other gain the
# headline's: through the gate (the headline's one-step run, which writes tuned_gains.yaml only
# if they pass), the figures, then every sweep of the README's table on the same flights: scenarios
# 1 and 3 with base seeds 0 and 1, scenario 3 with every rotor healthy, scenario 2 (4096 flights
# each), and the wide sweeps of results/sweep_wide (2048 each, base seed 2). Then the table
# (table.md). Run from anywhere:
#   bash results/tuning_rho/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
R=results/tuning_rho
python - <<'PY'
from tuning.gains_io import load_gains, save_gains
save_gains("results/tuning_rho/start.yaml",
           load_gains("results/tuning_no_rho/tuned_gains.yaml")._replace(rho_w=2.0),
           {"from": "results/tuning_no_rho/tuned_gains.yaml", "changed": "rho_w = 2"})
PY
python -m tuning.optimize --init $R/start.yaml --tune-filters --scenario scenario1 \
  --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
  --validate 512 --no-progress --out $R/tuned_gains.yaml > $R/gate.txt
python -m experiments.tune_robust --plots-only --out $R
bash results/tuning/sweeps.sh $R/tuned_gains.yaml $R "the headline with rho_w = 2"
