#!/usr/bin/env bash
# The yaw moment's yield at the rotor limits (docs/yaw_yield.md), added to the headline before it
# (results/tuning_no_yaw_yield/tuned_gains.yaml: yaw_yield 0) at three settings, and judged by the
# gate's one-step run on scenario 3's 512 gate flights (the paper's gains beside them, their own
# law). One table per variant goes to VARIANT.txt here. About 1.5 min a variant on the 2-core AMD
# EPYC. Run from the repository root: bash results/sensitivity/yaw_yield/run.sh
set -u
base=results/tuning_no_yaw_yield/tuned_gains.yaml
here=results/sensitivity/yaw_yield
out=$(mktemp -d)  # scratch: the variants and what the gate writes
for v in none:0:1 half:0.5:1 full:1:1 full_rollpitch_dob:1:0; do
  IFS=: read -r name w dob4 <<< "$v"
  python -m experiments.blend "$base" "$base" --t 0 --set yaw_yield="$w" --set dob_sat4="$dob4" \
    --out "$out/$name.yaml"
  python -m tuning.optimize --init "$out/$name.yaml" --tune-filters --scenario scenario3 \
    --law sat --seeds 2 --horizon 25 --steps 1 --validate 512 --no-progress \
    --out "$out/$name/tuned_gains.yaml" > "$here/$name.txt" 2>&1
  sed -i "s|$out|OUT|g" "$here/$name.txt"
done
