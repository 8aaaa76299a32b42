#!/usr/bin/env bash
# Gates of intermediate steps of this run (the gate's one-step run of results/tuning/run.sh on the
# gains of step N: step_gains.py). Run from the repository root:
#   bash results/tuning_rho_adam/steps.sh 5 10
set -eu
R=results/tuning_rho_adam
for n in "$@"; do
  python $R/step_gains.py "$n" $R/step$n.yaml
  python -m tuning.optimize --init $R/step$n.yaml --tune-filters --scenario scenario1 \
    --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
    --validate 512 --no-progress --out $R/step${n}_gate.yaml > $R/step${n}_gate.txt || true
done
