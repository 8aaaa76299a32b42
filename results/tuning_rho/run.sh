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
           load_gains("results/tuning/tuned_gains.yaml")._replace(rho_w=2.0),
           {"from": "results/tuning/tuned_gains.yaml", "changed": "rho_w = 2"})
PY
python -m tuning.optimize --init $R/start.yaml --tune-filters --scenario scenario1 \
  --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
  --validate 512 --no-progress --out $R/tuned_gains.yaml > $R/gate.txt
python -m experiments.tune_robust --plots-only --out $R
G=$R/tuned_gains.yaml
sweep() { python -m tuning.sweep --gains paper --compare $G --horizon 50 --no-figures --quiet "$@"; }
sweep --scenario scenario1 --seeds 4096 --out $R/sweep_scenario1
sweep --scenario scenario3 --seeds 4096 --out $R/sweep_scenario3
sweep --scenario scenario2 --seeds 4096 --out $R/sweep_scenario2
source results/sweep_wide/wide.sh
for s in scenario1 scenario2 scenario3; do
  sweep --scenario $s --seeds 2048 --seed 2 "${WIDE[@]}" --out $R/wide_$s
done
sweep --scenario scenario1 --seeds 4096 --seed 1 --out $R/sweep_scenario1_seed1
sweep --scenario scenario3 --seeds 4096 --seed 1 --out $R/sweep_scenario3_seed1
sweep --scenario scenario3 --seeds 4096 --vary lam=uniform:1,1 --out $R/sweep_scenario3_healthy
python -m experiments.sweep_table --label "the headline with rho_w = 2" --out $R/table.md --sweeps \
    "scenario 1=$R/sweep_scenario1" "scenario 1, base seed 1=$R/sweep_scenario1_seed1" \
    "scenario 3=$R/sweep_scenario3" "scenario 3, base seed 1=$R/sweep_scenario3_seed1" \
    "scenario 3, every rotor healthy=$R/sweep_scenario3_healthy" \
    "scenario 2, its lag-pole range=$R/sweep_scenario2" \
    "scenario 1, outside the spec (2048)=$R/wide_scenario1" \
    "scenario 2, outside the spec (2048)=$R/wide_scenario2" \
    "scenario 3, outside the spec (2048)=$R/wide_scenario3"
