#!/usr/bin/env bash
# CMA-ES aimed at scenario 3 (experiments.target_search --aim scenario3): the fewest scenario-3
# flights lost with scenario 1's tracking ratio held at 0.46x the paper's (the headline's level on
# the sweep), from the start of the Adam run whose quarter step is the headline
# (results/tuning_rho; the Adam run: results/tuning_rho_log50_resample). 121 evaluations on
# 48 / 16 / 256 flights of scenarios 1-3 from base seed 4, which no search, sweep or gate flies.
# Then its best point through the headline's gate (one-step run: tuned_gains.yaml if it passes)
# and against the paper's gains on the README's 4096-flight sweeps of scenarios 1 and 3 (table.md).
# Run from the repository root:
#   bash results/target_search_s3/run.sh
set -u
R=results/target_search_s3
python -m experiments.target_search --gains results/tuning_rho/tuned_gains.yaml \
  --aim scenario3 --ceiling 0.46 --seeds 48,16,256 --search-seed 4 --generations 10 --out $R \
  > $R/search.txt
python -m tuning.optimize --init $R/best.yaml --tune-filters --scenario scenario1 \
  --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
  --validate 512 --no-progress --out $R/tuned_gains.yaml > $R/gate.txt
for s in scenario1 scenario3; do
  python -m tuning.sweep --gains paper --compare $R/best.yaml --scenario $s --seeds 4096 \
    --horizon 50 --no-figures --quiet --out $R/sweep_$s
done
python -m experiments.sweep_table --label "the search's best" --out $R/table.md --sweeps \
  "scenario 1=$R/sweep_scenario1" "scenario 3=$R/sweep_scenario3"
