#!/usr/bin/env bash
# The tuner with the lead on the DOB's estimate (docs/dhat_lead.md): from start.yaml, the headline
# (results/tuning/tuned_gains.yaml at 2026-12-24 11:20, before the lead) with its H2-H4 command
# filters x1.1 in w_n and tau 0.2 s on x, y, z, the Adam preset of experiments.tune_robust for 30
# steps with --tune-dlead, then its gate and figures. Run from the repository root:
# bash results/tuning_dlead/run.sh [OUT]   (496 s on the 2-core AMD EPYC)
set -eu
out=${1:-results/tuning_dlead}
mkdir -p "$out"
python -m experiments.tune_robust --out "$out" --init results/tuning_dlead/start.yaml \
  --tune-dlead --steps 30 --no-progress > "$out/gate.txt"
python -m experiments.sensitivity --gains "$out/tuned_gains.yaml" --chain 1.05,1.1 --scenario3 \
  --seeds 256 --out "$out/chain_around_tuned.md"
