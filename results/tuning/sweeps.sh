#!/usr/bin/env bash
# Every sweep of the README's table for a gain set against the paper's, on the same flights:
# scenarios 1 and 3 with base seeds 0 and 1, scenario 3 with every rotor healthy, scenario 2
# (4096 flights each, 50 s), and the wide sweeps of results/sweep_wide (2048 each, base seed 2);
# then the table (OUT/table.md). About 40 min on the 2-core AMD EPYC. Run from the repository root:
#   bash results/tuning/sweeps.sh GAINS OUT LABEL
set -euo pipefail
G=$1 R=$2 label=$3
sweep() {
  python -m tuning.sweep --gains paper --compare "$G" --horizon 50 --no-figures --quiet "$@"
}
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
python -m experiments.sweep_table --label "$label" --out $R/table.md --sweeps \
    "scenario 1=$R/sweep_scenario1" "scenario 1, base seed 1=$R/sweep_scenario1_seed1" \
    "scenario 3=$R/sweep_scenario3" "scenario 3, base seed 1=$R/sweep_scenario3_seed1" \
    "scenario 3, every rotor healthy=$R/sweep_scenario3_healthy" \
    "scenario 2, its lag-pole range=$R/sweep_scenario2" \
    "scenario 1, outside the spec (2048)=$R/wide_scenario1" \
    "scenario 2, outside the spec (2048)=$R/wide_scenario2" \
    "scenario 3, outside the spec (2048)=$R/wide_scenario3"
