#!/usr/bin/env bash
# The search's best (tuned_gains.yaml here: best.yaml through the gate, rounded to float32) on
# every sweep of the README's table against the paper's gains on the same flights
# (results/tuning/sweeps.sh into all/, the table all/table.md), then the gate's three other sets
# (other_seeds/). About 45 min on the 2-core AMD EPYC. Not flown yet: a first version of this
# script flew tuning.sweep's commands of sweeps.sh for scenario 2 and the three wide sweeps into
# this folder (sweep_scenario2/, wide_scenario*/; table_more.md with run.sh's two) and was stopped
# there. Run from the repository root:
#   bash results/target_search_s3/more.sh
set -u
R=results/target_search_s3
bash results/tuning/sweeps.sh $R/tuned_gains.yaml $R/all "the search's best"
bash results/tuning/other_seeds/run.sh $R/tuned_gains.yaml $R/other_seeds
