#!/usr/bin/env bash
# Which of the headline's changes to the paper's gains loses the light airframes of ../run.sh
# (fly.sh: scenarios 2 and 3 with the mass 15–25 % below the model's, and the README's flights
# 0–511 of scenarios 1 and 3 within the spec), the paper's gains beside each set:
#   headline: results/tuning_no_rho/tuned_gains.yaml;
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
set -euo pipefail
cd "$(dirname "$0")/../../.."
source results/sweep_wide/light/fly.sh
python - <<'PY'
import numpy as np
from dobjax import scenarios
from tuning.gains_io import load_gains, save_gains
D = "results/sweep_wide/light"
head = load_gains("results/tuning_no_rho/tuned_gains.yaml")
paper = scenarios.scenario1()[2]
src = {"from": "results/tuning_no_rho/tuned_gains.yaml"}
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
V=(headline no_dlead dob_back k_back a_back l_back lead_back k12_back k3_back k4_back k56_back
   k1_back k2_back k12_half k2_6.5 k2_7)
XY=(headline k12_back k1_back k2_back k12_half k2_6.5 k2_7)
for v in "${V[@]}"; do light "$v"; done
for v in "${XY[@]}"; do spec "$v"; done
for s in scenario1 scenario3; do table $D/table_spec_$s.md spec_$s "${XY[@]}"; done
for s in scenario2 scenario3; do table $D/table_$s.md $s "${V[@]}"; done
