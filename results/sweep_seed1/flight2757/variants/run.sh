#!/usr/bin/env bash
# Changes to the headline that keep flight 2757's bound conditions (../swaps.txt), flown on the
# README's first 512 sweep flights of scenarios 1 and 3 beside the paper's gains: what they cost;
# then no_dlead_z and no_dlead_z_k5 on the README's two full 4096-flight sets of scenario 1 (base
# seeds 0 and 1).
#   dob_back:   the paper's DOB (L_d = 4/s, no lead on d-hat), every other gain the headline's;
#   no_dlead_z: the headline without the lead on d-hat in z;
#   no_dlead_z_k5: no_dlead_z with a stiffer z and heading loop (k5 = 3), scenario 1 only;
#   no_dlead_z_k56: no_dlead_z_k5 with a stiffer z-rate and yaw-rate loop too (k6 = 5): flown on
#   both 4096-flight sets of scenarios 1 and 3, on scenario 2's, on scenario 3's with every rotor
#   healthy, then through the gate (gate.txt).
set -euo pipefail
cd "$(dirname "$0")/../../../.."
D=results/sweep_seed1/flight2757/variants
python - <<'PY'
import numpy as np
from dobjax import scenarios
from tuning.gains_io import load_gains, save_gains
D = "results/sweep_seed1/flight2757/variants"
head = load_gains("results/tuning/tuned_gains.yaml")
paper = scenarios.scenario1()[2]
z = np.arange(6) == 4  # the z channel of dlead (x, y, roll, pitch, z, yaw); k5 acts on z
src = {"from": "results/tuning/tuned_gains.yaml"}
save_gains(f"{D}/dob_back/gains.yaml", head._replace(Ld=paper.Ld, dlead=np.zeros(6)),
           src | {"changed": "Ld = paper's, dlead = 0"})
no_dlead_z = head._replace(dlead=np.where(z, 0.0, head.dlead))
save_gains(f"{D}/no_dlead_z/gains.yaml", no_dlead_z, src | {"changed": "dlead in z = 0"})
k5 = no_dlead_z._replace(k=np.where(z, 3.0, head.k))
save_gains(f"{D}/no_dlead_z_k5/gains.yaml", k5, src | {"changed": "dlead in z = 0, k5 = 3"})
save_gains(f"{D}/no_dlead_z_k56/gains.yaml", k5._replace(k=np.where(np.arange(6) == 5, 5.0, k5.k)),
           src | {"changed": "dlead in z = 0, k5 = 3, k6 = 5"})
PY
for v in dob_back no_dlead_z; do
  for s in scenario1 scenario3; do
    python -m tuning.sweep --gains paper --compare $D/$v/gains.yaml --scenario $s --seeds 512 \
        --horizon 50 --no-figures --quiet --out $D/$v/sweep_$s
  done
done
python -m tuning.sweep --gains paper --compare $D/no_dlead_z_k5/gains.yaml --scenario scenario1 \
    --seeds 512 --horizon 50 --no-figures --quiet --out $D/no_dlead_z_k5/sweep_scenario1
for v in no_dlead_z no_dlead_z_k5; do
  for seed in 0 1; do
    python -m tuning.sweep --gains paper --compare $D/$v/gains.yaml --scenario scenario1 \
        --seeds 4096 --seed $seed --horizon 50 --devices 2 --no-figures --quiet \
        --out $D/$v/sweep_scenario1_4096_seed$seed
  done
done
G=$D/no_dlead_z_k56
for seed in 0 1; do
  for s in scenario1 scenario3; do
    python -m tuning.sweep --gains paper --compare $G/gains.yaml --scenario $s --seeds 4096 \
        --seed $seed --horizon 50 --devices 2 --no-figures --quiet \
        --out $G/sweep_${s}_4096_seed$seed
  done
done
python -m tuning.sweep --gains paper --compare $G/gains.yaml --scenario scenario2 --seeds 4096 \
    --horizon 50 --devices 2 --no-figures --quiet --out $G/sweep_scenario2_4096_seed0
python -m tuning.sweep --gains paper --compare $G/gains.yaml --scenario scenario3 --seeds 4096 \
    --horizon 50 --vary lam=uniform:1,1 --devices 2 --no-figures --quiet \
    --out $G/sweep_scenario3_healthy
out=$(mktemp -d)  # scratch: what the gate writes
python -m tuning.optimize --init $G/gains.yaml --tune-filters --scenario scenario1 \
    --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
    --validate 512 --no-progress --out "$out/tuned_gains.yaml" > $G/gate.txt
sed -i "s|$out|OUT|g" $G/gate.txt
