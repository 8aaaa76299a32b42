#!/usr/bin/env bash
# The actuator lead per channel (docs/lead.md) and the chain, on the validation gate's 512 flights
# per scenario (docs/candidates.md, "The actuator lead per channel"). Each variant is the headline
# before it (results/tuning_chain_x1/tuned_gains.yaml) with its H2-H4 chain scaled, the d-hat
# lead's clip, and the actuator lead per channel (thrust, roll, pitch, yaw) set as listed, flown
# through the gate's one-step run; its table goes to NAME.txt here. About 3.7 min a variant on the
# 2-core AMD EPYC. The rows were first flown from the same gains made in Python
# (experiments.sensitivity.scaled, tuning.gains_io.with_gain; the same values to float64 rounding).
# Run from the repository root: bash results/sensitivity/lead_per_channel/run.sh [OUT]
set -eu
here=results/sensitivity/lead_per_channel
out=${1:-$(mktemp -d)}  # scratch: the gains files and the gate's outputs
mkdir -p "$out"
base=results/tuning_chain_x1/tuned_gains.yaml
variant() {  # NAME CHAIN CLIP L_THRUST L_ROLL L_PITCH L_YAW [more --set NAME=VALUE]
  local name=$1 chain=$2 clip=$3 l1=$4 l2=$5 l3=$6 l4=$7
  shift 7
  python -m experiments.blend $base $base --t 0 --chain "$chain" --set dlead_clip="$clip" \
    --set lead1="$l1" --set lead2="$l2" --set lead3="$l3" --set lead4="$l4" "$@" \
    --out "$out/$name.yaml"
  python -m tuning.optimize --init "$out/$name.yaml" --tune-filters --scenario scenario1 \
    --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
    --validate 512 --no-progress --out "$out/$name/tuned_gains.yaml" > "$here/$name.txt" 2>&1 || true
}
L=1.1171084664629678  # the headline's lead before, on all four channels
variant c11_c06_L125 1.1 0.6 1.25 1.25 1.25 1.25
variant c11_c06_L140 1.1 0.6 1.4 1.4 1.4 1.4
variant c11_c06_L118 1.1 0.6 1.18 1.18 1.18 1.18
variant c11_c03_L125 1.1 0.3 1.25 1.25 1.25 1.25
variant c115_c06_L125 1.15 0.6 1.25 1.25 1.25 1.25
variant c115_c03 1.15 0.3 $L $L $L $L
variant c115_c03_rp 1.15 0.3 $L 1.35 1.35 $L
variant c115_c03_yaw 1.15 0.3 $L $L $L 1.35
variant c115_c03_thr 1.15 0.3 1.35 $L $L $L
variant c115_c03_noz 1.15 0.3 $L $L $L $L --set dlead5=0
variant c115_c03_noz_L125 1.15 0.3 1.25 1.25 1.25 1.25 --set dlead5=0
variant c115_c03_rp125 1.15 0.3 1 1.25 1.25 1  # today's headline (results/tuning/run.sh)
# a lag on thrust (L < 1), and the chain x 1.2
variant c115_c03_t08_rp125 1.15 0.3 0.8 1.25 1.25 1
variant c12_c03_t1_rp135 1.2 0.3 1 1.35 1.35 1
variant c12_c03_t08_rp135 1.2 0.3 0.8 1.35 1.35 1
