#!/usr/bin/env bash
# The t = 0.25 candidate against the paper's gains on more of the README's sweeps, as
# results/tuning_rho/run.sh flies the headline: scenario 2 (4096 flights) and the three sweeps
# outside the spec (results/sweep_wide/wide.sh, 2048 each, base seed 2); then their table
# (experiments.sweep_table). Run from the repository root:
#   bash results/tuning_rho_log50_resample/blend/t0.25_more.sh
set -euo pipefail
R=results/tuning_rho_log50_resample/blend
G=$R/t0.25.yaml
sweep() { python -m tuning.sweep --gains paper --compare $G --horizon 50 --no-figures --quiet "$@"; }
sweep --scenario scenario2 --seeds 4096 --out $R/more/sweep_scenario2
source results/sweep_wide/wide.sh
for s in scenario1 scenario2 scenario3; do
  sweep --scenario $s --seeds 2048 --seed 2 "${WIDE[@]}" --out $R/more/wide_$s
done
python -m experiments.sweep_table --label "t = 0.25" --out $R/more/table.md --sweeps \
    "scenario 2, its lag-pole range=$R/more/sweep_scenario2" \
    "scenario 1, outside the spec (2048)=$R/more/wide_scenario1" \
    "scenario 2, outside the spec (2048)=$R/more/wide_scenario2" \
    "scenario 3, outside the spec (2048)=$R/more/wide_scenario3"
