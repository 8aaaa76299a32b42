#!/usr/bin/env bash
# The headline and the paper's gains outside the uncertainty they were tuned and judged on: every
# range of tuning/default_uncertainty.yaml widened (mass and inertia ±25 %, drag ±50 %, failure
# severity 0.4–0.9 from 10–45 s, Dryden W6 5–40 m/s, rotor limits ±20 %, sensor noise × 0.25–3,
# rotor-lag pole 7–60 rad/s), 2048 flights per scenario, base seed 2. Then the table.
set -euo pipefail
cd "$(dirname "$0")/../.."
source results/sweep_wide/wide.sh
for s in scenario1 scenario2 scenario3; do
  python -m tuning.sweep --gains paper --compare results/tuning_no_rho/tuned_gains.yaml --scenario "$s" \
      --seeds 2048 --seed 2 --horizon 50 "${WIDE[@]}" --no-figures --quiet \
      --out "results/sweep_wide/$s"
done
python -m experiments.sweep_table --out results/sweep_wide/table.md --sweeps \
    "scenario 1, wide=results/sweep_wide/scenario1" "scenario 2, wide=results/sweep_wide/scenario2" \
    "scenario 3, wide=results/sweep_wide/scenario3"
