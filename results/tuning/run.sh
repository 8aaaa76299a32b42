#!/usr/bin/env bash
# The headline gains: a quarter of the way, in log gains, from the fourth target search's best point
# (results/target_search_margin) to the Adam run's gains (results/tuning_adam), with the yaw DOB
# gain L_d6 back at the paper's 4/s, the lead on the DOB's estimate at tau = 1/L_d on x, y and z
# (docs/dhat_lead.md; the three values are 1/L_d1, 1/L_d2, 1/L_d5, to the last digit), the H2-H4
# command filters x 1.15 in natural frequency, the rotor limits in the DOB's input on the roll,
# pitch and yaw moments (docs/dob_sat.md), the yaw moment's yield at the rotor limits
# (docs/yaw_yield.md), the actuator lead on roll and pitch only, 1.5 (thrust and yaw 1:
# docs/lead.md), eq (56)'s cross weight at 0.95 (docs/cross.md), and the thrust's effectiveness
# estimate at rho_w = 2 rad/s (docs/effectiveness.md). The headlines before each step are in
# results/tuning_no_dlead, tuning_chain_x1, tuning_no_dob_sat, tuning_no_yaw_yield,
# tuning_lead1.25, tuning_lead1.4 and tuning_no_rho (docs/headlines.md). Flown through
# the validation gate, which writes tuned_gains.yaml only if they pass, then the figures. Run from
# the repository root:
#   bash results/tuning/run.sh [OUT]
set -eu
out=${1:-results/tuning}
mkdir -p "$out"
python -m experiments.blend results/target_search_margin/best.yaml \
  results/tuning_adam/tuned_gains.yaml --t 0.25 --set Ld6=4 --set dlead1=0.2944812222851224 \
  --set dlead2=0.15807549310212918 --set dlead5=0.13139449958708027 --set lead1=1 \
  --set lead2=1.5 --set lead3=1.5 --set lead4=1 --set cross=0.95 --chain 1.15 --set dob_sat2=1 \
  --set dob_sat3=1 --set dob_sat4=1 --set yaw_yield=1 --set rho_w=2 --out "$out/blend.yaml"
python -m tuning.optimize --init "$out/blend.yaml" --tune-filters --scenario scenario1 \
  --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
  --validate 512 --no-progress --out "$out/tuned_gains.yaml" > "$out/gate.txt"
python -m experiments.tune_robust --plots-only --out "$out"
