#!/usr/bin/env bash
# The headline and the paper's gains outside the uncertainty they were tuned and judged on: every
# range of tuning/default_uncertainty.yaml widened (mass and inertia ±25 %, drag ±50 %, failure
# severity 0.4–0.9 from 10–45 s, Dryden W6 5–40 m/s, rotor limits ±20 %, sensor noise × 0.25–3,
# rotor-lag pole 7–60 rad/s), 2048 flights per scenario, base seed 2. Then the table.
set -euo pipefail
cd "$(dirname "$0")/../.."
WIDE=(--vary m=uniform:25% --vary I=uniform:25% --vary Cd=uniform:50% --vary lam=uniform:0.4,0.9
      --vary t_fail=uniform:10,45 --vary W6=uniform:5,40 --vary thrust_max=uniform:20%
      --vary noise_scale=uniform:0.25,3 --vary lag_pole=uniform:7,60)
for s in scenario1 scenario2 scenario3; do
  python -m tuning.sweep --gains paper --compare results/tuning/tuned_gains.yaml --scenario "$s" \
      --seeds 2048 --seed 2 --horizon 50 "${WIDE[@]}" --no-figures --quiet \
      --out "results/sweep_wide/$s"
done
python -m experiments.sweep_table --out results/sweep_wide/table.md --sweeps \
    "scenario 1, wide=results/sweep_wide/scenario1" "scenario 2, wide=results/sweep_wide/scenario2" \
    "scenario 3, wide=results/sweep_wide/scenario3"
