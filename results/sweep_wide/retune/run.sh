#!/usr/bin/env bash
# A short demonstration of "give --spec the range the airframe will meet": 10 Adam steps from the
# headline on scenarios 1-3 with the mass drawn ±25 % (the spec: ±10 %; 4 flights per scenario,
# 25 s), through the gate on 128 flights per scenario, then flown as ../light/run.sh flies its
# sets (../light/fly.sh). Table: table.md.
set -euo pipefail
cd "$(dirname "$0")/../../.."
source results/sweep_wide/light/fly.sh
R=results/sweep_wide/retune
python -m tuning.optimize --init results/tuning_no_rho/tuned_gains.yaml --tune-filters --scenario scenario1 \
  --scenario scenario2 --scenario scenario3 --vary m=uniform:25% --seeds 4 --horizon 25 \
  --steps 10 --validate 128 --no-progress --out $R/tuned_gains.yaml > $R/gate.txt || true
G=$R/tuned_gains.yaml
[ -f $G ] || G=$R/tuned_gains.rejected.yaml
mkdir -p $D/retune
cp $G $D/retune/gains.yaml
light retune
spec retune
grid $R/table.md headline k2_back retune
