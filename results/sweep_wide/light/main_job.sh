#!/usr/bin/env bash
# The README main job's gains (results/main_job/tuned_gains.yaml: k2 = 5.96) flown as run.sh flies
# its sets (fly.sh), beside the headline's and the paper's k2 rows. Table: main_job.md.
set -euo pipefail
cd "$(dirname "$0")/../../.."
source results/sweep_wide/light/fly.sh
mkdir -p $D/main_job
cp results/main_job/tuned_gains.yaml $D/main_job/gains.yaml
light main_job
spec main_job
grid $D/main_job.md headline k2_back main_job
