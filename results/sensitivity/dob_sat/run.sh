#!/usr/bin/env bash
# The rotor limits in the DOB's input (docs/dob_sat.md) on four sets of wrench channels, each
# added to the headline before it (results/tuning_no_dob_sat/tuned_gains.yaml: dob_sat 0), and
# judged by the gate's one-step run on scenario 3's 512 gate flights (the paper's gains beside
# them, their own law). One table per variant goes to VARIANT.txt here. About 1 min a variant on
# the 2-core AMD EPYC. Run from the repository root: bash results/sensitivity/dob_sat/run.sh
set -u
base=results/tuning_no_dob_sat/tuned_gains.yaml
here=results/sensitivity/dob_sat
out=$(mktemp -d)  # scratch: the variants and what the gate writes
for v in all:1,1,1,1 moments:0,1,1,1 rollpitch:0,1,1,0 thrust:1,0,0,0; do
  name=${v%%:*}; IFS=, read -r w1 w2 w3 w4 <<< "${v#*:}"
  python -m experiments.blend "$base" "$base" --t 0 --set dob_sat1="$w1" --set dob_sat2="$w2" \
    --set dob_sat3="$w3" --set dob_sat4="$w4" --out "$out/$name.yaml"
  python -m tuning.optimize --init "$out/$name.yaml" --tune-filters --scenario scenario3 \
    --law sat --seeds 2 --horizon 25 --steps 1 --validate 512 --no-progress \
    --out "$out/$name/tuned_gains.yaml" > "$here/$name.txt" 2>&1
  sed -i "s|$out|OUT|g" "$here/$name.txt"
done
