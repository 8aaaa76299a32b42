#!/usr/bin/env bash
# The search's best (tuned_gains.yaml here: best.yaml through the gate, rounded to float32) on the
# rest of the README's table (results/tuning/sweeps.sh, which keeps the sweeps already flown:
# run.sh's scenarios 1 and 3, flown with best.yaml), against the paper's gains on the same flights,
# the whole table in table.md; then the gate's three other sets (other_seeds/). About 25 min on the
# 2-core AMD EPYC. Run from the repository root:
#   bash results/target_search_s3/more.sh
set -u
R=results/target_search_s3
bash results/tuning/sweeps.sh $R/tuned_gains.yaml $R "the search's best"
bash results/tuning/other_seeds/run.sh $R/tuned_gains.yaml $R/other_seeds
