#!/usr/bin/env bash
# The search's best (tuned_gains.yaml here, through the gate) on the rest of the README's table
# (run.sh flew scenarios 1 and 3 with base seed 0): scenario 2, the wide sweeps, the second sets
# and scenario 3 with every rotor healthy, against the paper's gains on the same flights, then the
# whole table (table_all.md); and the gate's three other sets (other_seeds/). About 27 min on
# the 2-core AMD EPYC. Run from the repository root:
#   bash results/target_search_s3/more.sh
set -u
R=results/target_search_s3
G=$R/tuned_gains.yaml
sweep() {
  python -m tuning.sweep --gains paper --compare "$G" --horizon 50 --no-figures --quiet "$@"
}
sweep --scenario scenario2 --seeds 4096 --out $R/sweep_scenario2
source results/sweep_wide/wide.sh
for s in scenario1 scenario2 scenario3; do
  sweep --scenario $s --seeds 2048 --seed 2 "${WIDE[@]}" --out $R/wide_$s
done
sweep --scenario scenario1 --seeds 4096 --seed 1 --out $R/sweep_scenario1_seed1
sweep --scenario scenario3 --seeds 4096 --seed 1 --out $R/sweep_scenario3_seed1
sweep --scenario scenario3 --seeds 4096 --vary lam=uniform:1,1 --out $R/sweep_scenario3_healthy
python -m experiments.sweep_table --label "the search's best" --out $R/table_all.md --sweeps \
    "scenario 1=$R/sweep_scenario1" "scenario 1, base seed 1=$R/sweep_scenario1_seed1" \
    "scenario 3=$R/sweep_scenario3" "scenario 3, base seed 1=$R/sweep_scenario3_seed1" \
    "scenario 3, every rotor healthy=$R/sweep_scenario3_healthy" \
    "scenario 2, its lag-pole range=$R/sweep_scenario2" \
    "scenario 1, outside the spec (2048)=$R/wide_scenario1" \
    "scenario 2, outside the spec (2048)=$R/wide_scenario2" \
    "scenario 3, outside the spec (2048)=$R/wide_scenario3"
bash results/tuning/other_seeds/run.sh $G $R/other_seeds
