#!/usr/bin/env bash
# Adam from the headline (results/tuning_rho/tuned_gains.yaml, with the effectiveness estimate): the
# Adam preset of experiments.tune_robust (scenarios 1-3, 28 variables, sat, the scenarios'
# objectives averaged) at lr 0.02 for 20 steps, the result the step best on 32 monitor flights
# per scenario; then its gate and figures. Then the gates of steps 5 and 10 (steps.sh) and step 5
# against the headline on 1024 sweep flights (sweeps.sh, compare.py). Run from the repository root:
#   bash results/tuning_rho_adam/run.sh
set -eu
R=results/tuning_rho_adam
python -m experiments.tune_robust --out $R --init results/tuning_rho/tuned_gains.yaml --steps 20 \
  --lr 0.02 --monitor 32 --no-progress > $R/gate.txt || true
bash $R/steps.sh 5 10
bash $R/sweeps.sh
python $R/compare.py > $R/compare.md
