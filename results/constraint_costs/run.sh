#!/usr/bin/env bash
# What each limit costs: the Adam run's command (experiments/tune_robust.py --preset adam) with one
# limit relaxed at a time, then scenario 1's sweep flights 0-511 (50 s) flown with the paper's gains
# and the result. Run from the repository root: bash results/constraint_costs/run.sh [OUT]
# (about 13 min per run and 1.5 min per sweep on the 2-core Xeon).
set -u
out=${1:-results/constraint_costs}
run() {
  name=$1; shift
  python -m experiments.tune_robust --preset adam --out "$out/$name" --no-progress "$@" \
    > "$out/$name/gate.txt"
  gains=$out/$name/tuned_gains.yaml
  [ -f "$gains" ] || gains=$out/$name/tuned_gains.rejected.yaml   # refused by the gate: flown anyway
  python -m tuning.sweep --gains paper --compare "$gains" --scenario scenario1 --seeds 512 \
    --horizon 50 --out "$out/$name/sweep_scenario1"
}
for d in baseline nochatter nosaturation notilt nobounds; do mkdir -p "$out/$d"; done
run baseline
run nochatter --max-chatter 1000
run nosaturation --max-saturation 1
run notilt --max-tilt 90
run nobounds --safety 0
