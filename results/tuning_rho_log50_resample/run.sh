#!/usr/bin/env bash
# results/tuning_rho_log50/run.sh with fresh training flights at every step (--resample: 8 per
# scenario and step, 160 over the run, instead of one fixed 8): Adam from the headline, the
# scenarios combined by their logs, 50 s training and monitor flights, the 50 s gate; then
# against the headline on the README's 4096 sweep flights of scenarios 1 and 3. Run from the
# repository root:
#   bash results/tuning_rho_log50_resample/run.sh
set -eu
bash results/tuning_rho_log/run.sh results/tuning_rho_log50_resample --horizon 50 \
  --validate-horizon 50 --resample
