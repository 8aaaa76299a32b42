#!/usr/bin/env bash
# The headline gains until 2026-12-24 noon, before the lead on the DOB's estimate (now
# results/tuning, docs/dhat_lead.md): a quarter of the way, in log gains, from the fourth target search's best point
# (results/target_search_margin) to the Adam run's gains (results/tuning_adam), with the yaw DOB
# gain L_d6 back at the paper's 4/s, flown through the validation gate, which writes
# tuned_gains.yaml only if they pass, then the figures. Run from the repository root:
# bash results/tuning_no_dlead/run.sh [OUT]   (about 3 min on the 2-core AMD EPYC)
set -eu
out=${1:-results/tuning_no_dlead}
mkdir -p "$out"
python -m experiments.blend results/target_search_margin/best.yaml \
  results/tuning_adam/tuned_gains.yaml --t 0.25 --set Ld6=4 --out "$out/blend.yaml"
python -m tuning.optimize --init "$out/blend.yaml" --tune-filters --scenario scenario1 \
  --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
  --validate 512 --no-progress --out "$out/tuned_gains.yaml" > "$out/gate.txt"
python -m experiments.tune_robust --plots-only --out "$out"
