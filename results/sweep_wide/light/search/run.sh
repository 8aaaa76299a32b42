#!/usr/bin/env bash
# CMA-ES on issue 9's criterion with the light airframes priced too (experiments.target_search
# --light: 32 and 64 flights of scenarios 2 and 3 with the mass 15-25 % below the model's, each lost
# beyond the paper's priced as scenarios 2 and 3's), from the headline with the paper's k2
# (../k2_back/gains.yaml), on the search's default flights (48, 16, 96; base seed 1). Ten
# generations of 12 (the run was started with --generations 16 and stopped after the tenth; the
# search is deterministic, so this command gives the same ten): log.jsonl, best.yaml.
set -euo pipefail
cd "$(dirname "$0")/../../../.."
python -m experiments.target_search --gains results/sweep_wide/light/k2_back/gains.yaml \
  --light 32,64 --generations 10 --out results/sweep_wide/light/search
