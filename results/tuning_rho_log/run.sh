#!/usr/bin/env bash
# Adam from the headline (results/tuning_rho/tuned_gains.yaml, with the effectiveness estimate) with
# the scenarios combined by the log of their objectives (--combine log: docs/tuning.md,
# "Combining scenarios"), the Adam preset of experiments.tune_robust (scenarios 1-3, 28
# variables, sat) at lr 0.02 for 20 steps, the result the step best on 32 monitor flights per
# scenario; then its gate and figures. results/tuning_rho_adam/run.sh is the same run with the
# scenarios' objectives averaged. Run from the repository root:
#   bash results/tuning_rho_log/run.sh [OUT] [EXTRA TUNER FLAGS]
set -eu
out=${1:-results/tuning_rho_log}
mkdir -p "$out"
python -m experiments.tune_robust --out "$out" --init results/tuning_rho/tuned_gains.yaml \
  --combine log --steps 20 --lr 0.02 --monitor 32 --no-progress "${@:2}" > "$out/gate.txt" || true
# Then against the headline on the README's 4096 sweep flights of scenarios 1 and 3
bash results/tuning_rho_adam/sweeps.sh "$out/tuned_gains.yaml" "$out" 4096
python results/tuning_rho_adam/compare.py --dir "$out" --label "log-combined Adam" > "$out/compare.md"
