#!/usr/bin/env bash
# The flights lost with every rotor healthy, and what around the headline with the lead at 1.25
# (results/tuning_lead1.25: lead 1.25 on roll and pitch, H2-H4 x 1.15) keeps them: its actuator
# lead on roll and pitch raised, its H2-H4 chain slowed, eq (56)'s cross weight at 0.75.
# Variants go to a scratch folder; the tables to screen.txt and loss_times.md here. About 10 min
# on the 2-core AMD EPYC. Run from the repository root:
#   bash results/sensitivity/healthy_losses/run.sh
set -eu
here=results/sensitivity/healthy_losses
base=results/tuning_lead1.25/tuned_gains.yaml
v=$(mktemp -d)
blend() { python -m experiments.blend "$base" "$base" --t 0 "${@:2}" --out "$v/$1.yaml" > /dev/null; }
blend lead1.25
for L in 1.4 1.45 1.5 1.6 1.8; do blend "lead$L" --set lead2=$L --set lead3=$L; done
for F in 1 1.05 1.1; do blend "chain$F" --chain "$(python -c "print($F / 1.15)")"; done
blend cross0.75 --set cross=0.75
sets=""
for n in lead1.25 lead1.4 lead1.45 lead1.5 lead1.6 lead1.8 chain1 chain1.05 chain1.1 cross0.75; do
  sets="$sets $n=$v/$n.yaml"
done
python "$here/screen.py" $sets > "$here/screen.txt"
# the lead raised further with eq (56)'s cross weight lowered, which takes back chattering
for c in "1.5 0.95" "1.5 0.9" "1.6 0.85"; do
  set -- $c; blend "lead$1_cross$2" --set lead2=$1 --set lead3=$1 --set cross=$2
done
python "$here/screen.py" lead1.5_cross0.95=$v/lead1.5_cross0.95.yaml \
  lead1.5_cross0.9=$v/lead1.5_cross0.9.yaml lead1.6_cross0.85=$v/lead1.6_cross0.85.yaml \
  > "$here/screen_cross.txt"
python "$here/loss_times.py" results/sweep_scenario3/flights.csv \
  tuned_gains=results/tuning/tuned_gains.yaml > "$here/loss_times.md"
for h in lead1.4 lead1.25; do
  python "$here/loss_times.py" "results/tuning_$h/sweep_scenario3/flights.csv" \
    "tuned_gains=results/tuning_$h/tuned_gains.yaml" | tail -n 3 \
    | sed "s/^| tuned_gains |/| tuned_gains of results\/tuning_$h |/" >> "$here/loss_times.md"
done
