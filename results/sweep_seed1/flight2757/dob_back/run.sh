#!/usr/bin/env bash
# The headline with its DOB put back to the paper's (L_d = 4/s, no lead on d-hat), every other gain
# the headline's: what the change that keeps flight 2757 costs on the README's first 512 sweep
# flights of scenarios 1 and 3 (the paper's gains beside it).
set -euo pipefail
cd "$(dirname "$0")/../../../.."
D=results/sweep_seed1/flight2757/dob_back
python - <<'PY'
import numpy as np
from dobjax import scenarios
from tuning.gains_io import load_gains, save_gains
head = load_gains("results/tuning/tuned_gains.yaml")
paper = scenarios.scenario1()[2]
save_gains("results/sweep_seed1/flight2757/dob_back/gains.yaml",
           head._replace(Ld=paper.Ld, dlead=np.zeros_like(head.dlead)),
           {"from": "results/tuning/tuned_gains.yaml", "changed": "Ld = paper's, dlead = 0"})
PY
python -m tuning.sweep --gains paper --compare $D/gains.yaml --scenario scenario1 --seeds 512 \
    --horizon 50 --no-figures --quiet --out $D/sweep_scenario1
python -m tuning.sweep --gains paper --compare $D/gains.yaml --scenario scenario3 --seeds 512 \
    --horizon 50 --no-figures --quiet --out $D/sweep_scenario3
