#!/usr/bin/env bash
# The headline gains: a quarter of the way, in log gains (experiments.blend), from the headline
# before them (results/tuning_rho: the thrust's effectiveness estimate on, docs/headlines.md) to
# the gains of Adam run from there on fresh 50 s flights at every step with the scenarios combined
# by their logs (results/tuning_rho_log50_resample; docs/candidates.md, last section). The
# headlines before them are in results/tuning_no_dlead, tuning_chain_x1, tuning_no_dob_sat,
# tuning_no_yaw_yield, tuning_lead1.25, tuning_lead1.4, tuning_no_rho and tuning_rho
# (docs/headlines.md). Flown through the validation gate, which writes tuned_gains.yaml only if
# they pass, then the figures. Run from the repository root:
#   bash results/tuning/run.sh [OUT]
set -eu
out=${1:-results/tuning}
mkdir -p "$out"
python -m experiments.blend results/tuning_rho/tuned_gains.yaml \
  results/tuning_rho_log50_resample/tuned_gains.yaml --t 0.25 --out "$out/blend.yaml"
python -m tuning.optimize --init "$out/blend.yaml" --tune-filters --scenario scenario1 \
  --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
  --validate 512 --no-progress --out "$out/tuned_gains.yaml" > "$out/gate.txt"
python -m experiments.tune_robust --plots-only --out "$out"
