#!/usr/bin/env bash
# The t = 0.25 candidate against the paper's gains on the README's second sweep sets (base seed 1,
# 4096 flights each, scenarios 1 and 3) and on scenario 3 with every rotor healthy, as
# results/tuning_rho/run.sh flies the headline; then their tables. Run from the repository root:
#   bash results/tuning_rho_log50_resample/blend/t0.25_seed1.sh
set -euo pipefail
R=results/tuning_rho_log50_resample/blend
G=$R/t0.25.yaml
sweep() { python -m tuning.sweep --gains paper --compare $G --horizon 50 --no-figures --quiet "$@"; }
sweep --scenario scenario1 --seeds 4096 --seed 1 --out $R/more/sweep_scenario1_seed1
sweep --scenario scenario3 --seeds 4096 --seed 1 --out $R/more/sweep_scenario3_seed1
python -m experiments.sweep_table --label "t = 0.25" --out $R/more/table_seed1.md --sweeps \
    "scenario 1, base seed 1=$R/more/sweep_scenario1_seed1" \
    "scenario 3, base seed 1=$R/more/sweep_scenario3_seed1"
# and scenario 3 with every rotor healthy (4096 flights, base seed 0)
sweep --scenario scenario3 --seeds 4096 --vary lam=uniform:1,1 --out $R/more/sweep_scenario3_healthy
python -m experiments.sweep_table --label "t = 0.25" --out $R/more/table_healthy.md --sweeps \
    "scenario 3, every rotor healthy=$R/more/sweep_scenario3_healthy"
