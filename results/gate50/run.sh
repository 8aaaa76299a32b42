#!/usr/bin/env bash
# The validation gate on the sweep's own flights (--validate-horizon 50: flights 0-511 of the
# README's 50 s sweeps, failure onsets 20-40 s) for the headline of the day (results/tuning_rho,
# now the one before the headline) and for the log-combined Adam run from it
# (results/tuning_rho_log), as the headline's one-step gate run (results/tuning/run.sh) with that
# one flag. Run from the repository root:
#   bash results/gate50/run.sh
set -u
R=results/gate50
gate50() {
  python -m tuning.optimize --init "$1" --tune-filters --scenario scenario1 --scenario scenario2 \
    --scenario scenario3 --law sat --seeds 2 --horizon 25 --steps 1 --validate 512 \
    --validate-horizon 50 --no-progress --out "$R/$2.yaml" > "$R/$2.txt"
}
gate50 results/tuning_rho/tuned_gains.yaml headline
gate50 results/tuning_rho_log/tuned_gains.yaml log_combined
python - <<'PY'
import numpy as np
from tuning.sweep_io import read_flights
for s in ("scenario1", "scenario3"):
    paper, head = read_flights(f"results/tuning_rho/sweep_{s}/flights.csv").metrics.values()
    print(s, "sweep flights 0-511 lost, paper / headline:",
          int(np.sum(np.asarray(paper["diverged"])[:512])), "/",
          int(np.sum(np.asarray(head["diverged"])[:512])))
PY
