#!/usr/bin/env bash
# Which of the headline's changes to the paper's gains loses the light airframes of ../run.sh:
# scenarios 2 and 3 with the mass 15–25 % below the model's (1.6875–1.9125 kg; the other draws
# the default spec's), 256 flights each (base seed 3), the paper's gains beside each set:
#   headline: results/tuning/tuned_gains.yaml;
#   no_dlead: the headline without its lead on d-hat (dlead = 0);
#   dob_back: the paper's DOB (L_d and no lead on d-hat), every other gain the headline's;
#   k_back: the paper's k (eqs 32–80's k1…k6), every other gain the headline's;
#   a_back: the paper's command filters (a), every other gain the headline's;
#   l_back: the paper's l (the switching gains of eqs 49, 65, 80) and eps;
#   lead_back: no actuator lead (lead = 1) and eq (56)'s cross term whole (cross = 1);
#   k12_back, k3_back, k4_back, k56_back: the paper's k1 and k2 (x, y), k3 (roll and pitch),
#   k4 (their rates), k5 and k6 (z and heading), one pair at a time;
#   k1_back, k2_back: the paper's k1 alone, k2 alone; k12_half: k1 and k2 halfway (geometric mean
#   of the paper's and the headline's); k2_6.5, k2_7: the headline with k2 = 6.5, 7 (paper 6,
#   headline 7.84).
# Then the x, y sets within the spec: the README's sweep flights 0–511 (base seed 0, default spec)
# of scenarios 1 and 3.
set -euo pipefail
cd "$(dirname "$0")/../../.."
D=results/sweep_wide/light
python - <<'PY'
import numpy as np
from dobjax import scenarios
from tuning.gains_io import load_gains, save_gains
D = "results/sweep_wide/light"
head = load_gains("results/tuning/tuned_gains.yaml")
paper = scenarios.scenario1()[2]
src = {"from": "results/tuning/tuned_gains.yaml"}
for name, g, what in (
        ("headline", head, "nothing"),
        ("no_dlead", head._replace(dlead=np.zeros(6)), "dlead = 0"),
        ("dob_back", head._replace(Ld=paper.Ld, dlead=np.zeros(6)), "Ld = paper's, dlead = 0"),
        ("k_back", head._replace(k=paper.k), "k = paper's"),
        ("a_back", head._replace(a=paper.a), "a = paper's"),
        ("l_back", head._replace(l=paper.l, eps=paper.eps), "l, eps = paper's"),
        ("lead_back", head._replace(lead=np.ones(4), cross=1.0), "lead = 1, cross = 1"),
        *((f"k{''.join(str(i + 1) for i in idx)}_back",
           head._replace(k=np.where(np.isin(np.arange(6), idx), paper.k, head.k)),
           f"k{''.join(str(i + 1) for i in idx)} = paper's")
          for idx in ((0, 1), (2,), (3,), (4, 5), (0,), (1,))),
        ("k12_half", head._replace(k=np.where(np.arange(6) < 2, np.sqrt(paper.k * head.k), head.k)),
         "k1, k2 = sqrt(paper's x headline's)"),
        *((f"k2_{v:g}", head._replace(k=np.where(np.arange(6) == 1, v, head.k)), f"k2 = {v:g}")
          for v in (6.5, 7.0))):
    save_gains(f"{D}/{name}/gains.yaml", g, src | {"changed": what})
PY
V=(${V_ONLY:-headline no_dlead dob_back k_back a_back l_back lead_back k12_back k3_back k4_back
   k56_back k1_back k2_back k12_half k2_6.5 k2_7})
XY=(${XY_ONLY:-headline k12_back k1_back k2_back k12_half k2_6.5 k2_7})
for v in "${V[@]}"; do
  for s in scenario2 scenario3; do
    python -m tuning.sweep --gains paper --compare $D/$v/gains.yaml --scenario $s --seeds 256 \
        --seed 3 --horizon 50 --vary m=uniform:1.6875,1.9125 --no-figures --quiet \
        --out $D/$v/$s
  done
done
for v in "${XY[@]}"; do
  for s in scenario1 scenario3; do
    python -m tuning.sweep --gains paper --compare $D/$v/gains.yaml --scenario $s --seeds 512 \
        --horizon 50 --no-figures --quiet --out $D/$v/spec_$s
  done
done
for s in scenario1 scenario3; do
  rows=()
  for v in "${XY[@]}"; do rows+=("$v=$D/$v/spec_$s"); done
  python -m experiments.sweep_table --label "this set" --out $D/table_spec_$s.md \
      --sweeps "${rows[@]}"
done
for s in scenario2 scenario3; do
  rows=()
  for v in "${V[@]}"; do rows+=("$v=$D/$v/$s"); done
  python -m experiments.sweep_table --label "this set" --out $D/table_$s.md \
      --sweeps "${rows[@]}"
done
