# What run.sh and k12_grid.sh fly each gain set on (sourced; D is this folder): the light airframes
# of scenarios 2 and 3 (mass 1.6875–1.9125 kg, 15–25 % below the model's; the other draws the
# spec's; 256 flights, base seed 3) and the README's sweep flights 0–511 of scenarios 1 and 3.
D=results/sweep_wide/light
light() {  # light SET: $D/SET/{scenario2,scenario3}
  local s
  for s in scenario2 scenario3; do
    python -m tuning.sweep --gains paper --compare $D/$1/gains.yaml --scenario $s --seeds 256 \
        --seed 3 --horizon 50 --vary m=uniform:1.6875,1.9125 --no-figures --quiet --out $D/$1/$s
  done
}
spec() {  # spec SET: $D/SET/{spec_scenario1,spec_scenario3}
  local s
  for s in scenario1 scenario3; do
    python -m tuning.sweep --gains paper --compare $D/$1/gains.yaml --scenario $s --seeds 512 \
        --horizon 50 --no-figures --quiet --out $D/$1/spec_$s
  done
}
table() {  # table OUT SWEEP SET...: one row per SET of $D/SET/SWEEP
  local out=$1 sweep=$2 rows=() v
  shift 2
  for v in "$@"; do rows+=("$v=$D/$v/$sweep"); done
  python -m experiments.sweep_table --label "this set" --out "$out" --sweeps "${rows[@]}"
}
grid() {  # grid OUT SET...: every SET's light and within-spec sweeps, a row each
  local out=$1 rows=() v s
  shift
  for v in "$@"; do
    for s in scenario2 scenario3; do rows+=("$v, light $s=$D/$v/$s"); done
    for s in scenario1 scenario3; do rows+=("$v, spec $s=$D/$v/spec_$s"); done
  done
  python -m experiments.sweep_table --label "this set" --out "$out" --sweeps "${rows[@]}"
}
