#!/usr/bin/env bash
# results/tuning_rho_log/run.sh on the sweep's 50 s flights: Adam from the headline with the
# scenarios combined by their logs, training and monitor flights of 50 s (failure onsets redrawn
# in 10-38 s), gated on the sweep's own flights (--validate-horizon 50); then against the headline
# on the README's 4096 sweep flights of scenarios 1 and 3. Run from the repository root:
#   bash results/tuning_rho_log50/run.sh
set -eu
bash results/tuning_rho_log/run.sh results/tuning_rho_log50 --horizon 50 --validate-horizon 50
