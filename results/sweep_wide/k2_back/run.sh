#!/usr/bin/env bash
# The headline with the paper's k2 (6, the x and y velocity-loop gain; ../light/run.sh writes the
# gains) on every sweep of the README's table, the same flights: scenario 1 and 3 with base seeds 0
# and 1, scenario 2, scenario 3 with every rotor healthy (4096 flights each), and ../run.sh's wide
# sweeps (2048 each, base seed 2). Then the table (table.md).
set -euo pipefail
cd "$(dirname "$0")/../../.."
D=results/sweep_wide/k2_back
G=results/sweep_wide/light/k2_back/gains.yaml
sweep() { python -m tuning.sweep --gains paper --compare $G --horizon 50 --no-figures --quiet "$@"; }
sweep --scenario scenario1 --seeds 4096 --out $D/scenario1
sweep --scenario scenario1 --seeds 4096 --seed 1 --out $D/scenario1_seed1
sweep --scenario scenario3 --seeds 4096 --out $D/scenario3
sweep --scenario scenario3 --seeds 4096 --seed 1 --out $D/scenario3_seed1
sweep --scenario scenario3 --seeds 4096 --vary lam=uniform:1,1 --out $D/scenario3_healthy
sweep --scenario scenario2 --seeds 4096 --out $D/scenario2
source results/sweep_wide/wide.sh
for s in scenario1 scenario2 scenario3; do
  sweep --scenario $s --seeds 2048 --seed 2 "${WIDE[@]}" --out $D/wide_$s
done
python -m experiments.sweep_table --label "k2 = 6" --out $D/table.md --sweeps \
    "scenario 1=$D/scenario1" "scenario 1, base seed 1=$D/scenario1_seed1" \
    "scenario 3=$D/scenario3" "scenario 3, base seed 1=$D/scenario3_seed1" \
    "scenario 3, every rotor healthy=$D/scenario3_healthy" "scenario 2, its lag-pole range=$D/scenario2" \
    "scenario 1, wide=$D/wide_scenario1" "scenario 2, wide=$D/wide_scenario2" \
    "scenario 3, wide=$D/wide_scenario3"
