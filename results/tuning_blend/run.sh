#!/usr/bin/env bash
# The headline (results/tuning/run.sh's blend, gate and figures, here) on every sweep of the
# README's table against the paper's gains (results/tuning/sweeps.sh), then its table (table.md).
# About 45 min on the 2-core AMD EPYC. Run from the repository root:
#   bash results/tuning_blend/run.sh
set -euo pipefail
R=results/tuning_blend
bash results/tuning/run.sh $R
bash results/tuning/sweeps.sh $R/tuned_gains.yaml $R "the headline"
