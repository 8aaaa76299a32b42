#!/usr/bin/env bash
# The t = 0.25 blend (t0.25.yaml, from run.sh) against the headline on all 4096 flights of the
# README's scenario-1 and scenario-3 sweeps, then through the headline's one-step gate run
# (results/tuning/run.sh's command) at 25 s and at the sweep's 50 s (--validate-horizon 50).
# Run from the repository root:
#   bash results/tuning_rho_log50_resample/blend/t0.25_full.sh
set -u
R=results/tuning_rho_log50_resample/blend
bash results/tuning_rho_adam/sweeps.sh $R/t0.25.yaml $R/t0.25_4096 4096
python results/tuning_rho_adam/compare.py --dir $R/t0.25_4096 --label "t = 0.25" \
  > $R/t0.25_4096/compare.md
for h in 25 50; do
  python -m tuning.optimize --init $R/t0.25.yaml --tune-filters --scenario scenario1 \
    --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
    --validate 512 --validate-horizon $h --no-progress --out $R/t0.25_gate$h.yaml \
    > $R/t0.25_gate$h.txt
done  # (--validate-horizon 25 = --horizon: the headline's own gate, results/tuning/gate.txt)
