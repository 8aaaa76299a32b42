#!/usr/bin/env bash
# CMA-ES aimed at scenario 3 (experiments.target_search --aim scenario3): the fewest scenario-3
# flights lost with scenario 1's tracking ratio held at 0.526x the paper's, the headline's on the
# search flights (0.462x on the sweep; headline/, `--generations 0` from the headline, gives it),
# from the start of the Adam run whose quarter step is the headline (results/tuning_rho; the Adam
# run: results/tuning_rho_log50_resample). Flights: 128 / 16 / 512 of scenarios 1-3 from base
# seed 4, which no search, sweep or gate flies. With CMA-ES's default step (sigma0 = 0.1 in log
# gains) 4 generations (sigma0_0.1/), then with sigma0 = 0.03 (the headline's quarter step moved
# each gain by under 5 %) 10 generations, 121 evaluations, here. Then that search's best point
# through the headline's gate (one-step run: tuned_gains.yaml if it passes) and against the
# paper's gains on the README's 4096-flight sweeps of scenarios 1 and 3 (table.md). Run from the
# repository root:
#   bash results/target_search_s3/run.sh
set -u
R=results/target_search_s3
search() {  # OUT GENERATIONS [FLAGS ...]
  local out=$1 gens=$2
  shift 2
  mkdir -p "$out"
  python -m experiments.target_search --aim scenario3 --ceiling 0.526 --seeds 128,16,512 \
    --search-seed 4 --generations "$gens" --out "$out" "$@" > "$out/search.txt"
  rm -f "$out/state.pkl"
}
search $R/headline 0 --gains results/tuning/tuned_gains.yaml
search $R/sigma0_0.1 4 --gains results/tuning_rho/tuned_gains.yaml
search $R 10 --gains results/tuning_rho/tuned_gains.yaml --sigma0 0.03
python -m tuning.optimize --init $R/best.yaml --tune-filters --scenario scenario1 \
  --scenario scenario2 --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 \
  --validate 512 --no-progress --out $R/tuned_gains.yaml > $R/gate.txt
for s in scenario1 scenario3; do
  python -m tuning.sweep --gains paper --compare $R/best.yaml --scenario $s --seeds 4096 \
    --horizon 50 --no-figures --quiet --out $R/sweep_$s
done
python -m experiments.sweep_table --label "the search's best" --out $R/table.md --sweeps \
  "scenario 1=$R/sweep_scenario1" "scenario 3=$R/sweep_scenario3"
