#!/usr/bin/env bash
# Between the headline (t = 0) and this run's gains (t = 1) in log gains (experiments.blend), at
# t = 0.25 and 0.5: each against the headline on the first 1024 flights of the README's scenario-1
# and scenario-3 sweeps (sweeps.sh, compare.py). Run from the repository root:
#   bash results/tuning_rho_log50_resample/blend/run.sh
set -eu
R=results/tuning_rho_log50_resample/blend
for t in 0.25 0.5; do
  python -m experiments.blend results/tuning_rho/tuned_gains.yaml \
    results/tuning_rho_log50_resample/tuned_gains.yaml --t $t --out $R/t$t.yaml
  bash results/tuning_rho_adam/sweeps.sh $R/t$t.yaml $R/t$t 1024
  python results/tuning_rho_adam/compare.py --dir $R/t$t --label "t = $t" > $R/t$t/compare.md
done
