#!/usr/bin/env bash
# The headline before the effectiveness estimate (results/tuning_no_rho) with the estimate on at
# rho_w = 2 rad/s (docs/effectiveness.md; results/sweep_wide/light/rho/ chose the rate), every
# other gain its own: the headline of the afternoon of 2026-12-25, before the blend that is the
# headline now (results/tuning/run.sh). Through the gate (the headline's one-step run, which writes
# tuned_gains.yaml only if they pass), the figures, then every sweep of the README's table on the
# same flights (results/tuning/sweeps.sh) and its table (table.md). The gate's three other sets:
# other_seeds/ (bash results/tuning/other_seeds/run.sh results/tuning_rho/tuned_gains.yaml
# results/tuning_rho/other_seeds). Run from anywhere:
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
