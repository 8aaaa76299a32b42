#!/usr/bin/env bash
# A candidate against the headline on the first N flights of the README's scenario-1 and
# scenario-3 sweeps (base seed 0, 50 s; the paper's gains on the same flights are in
# results/tuning_rho/sweep_scenario*/flights.csv; compare.py puts the three side by side).
# Run from the repository root:
#   bash results/tuning_rho_adam/sweeps.sh [CANDIDATE.yaml] [OUT] [N]
# (default: step 5 of this run through its gate, here, 1024 flights)
set -eu
R=results/tuning_rho_adam
cand=${1:-$R/step5_gate.yaml}
out=${2:-$R}
n=${3:-1024}
for s in scenario1 scenario3; do
  python -m tuning.sweep --gains results/tuning_rho/tuned_gains.yaml --compare "$cand" \
    --scenario $s --seeds "$n" --horizon 50 --no-figures --quiet --out "$out/sweep_$s"
done
