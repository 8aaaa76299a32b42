#!/usr/bin/env bash
# The headline's gate on three more sets of 512 flights per scenario, drawn as the gate's are but
# from base seeds 5, 6 and 7 of the seed scheme (`--seed`): flights that chose nothing. Each
# table goes to seedS.txt here (the run exits 1 where a check fails; the script goes on).
# About 2.5 min a seed on the 2-core AMD EPYC. Run from the repository root:
# bash results/tuning/other_seeds/run.sh [GAINS] [TABLES]   (the headline before it:
#   bash results/tuning/other_seeds/run.sh results/tuning_lead1.25/tuned_gains.yaml results/tuning_lead1.25/other_seeds)
set -u
gains=${1:-results/tuning/tuned_gains.yaml}
here=${2:-results/tuning/other_seeds}
out=$(mktemp -d)  # scratch: what the gate writes
mkdir -p "$here"
for s in 5 6 7; do
  python -m tuning.optimize --init "$gains" --tune-filters --scenario scenario1 \
    --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
    --validate 512 --seed "$s" --no-progress --out "$out/seed$s/tuned_gains.yaml" \
    > "$here/seed$s.txt" 2>&1
  sed -i "s|$out|OUT|g" "$here/seed$s.txt"  # the scratch folder's name changes every run
done
