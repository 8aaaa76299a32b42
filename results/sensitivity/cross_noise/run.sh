#!/usr/bin/env bash
# The study of noise_paths.py, variant by variant, then its table (table.md). 128 flights per
# scenario; about 20 s per scenario-3-only variant and 70 s per variant of all three scenarios
# on the 2-core AMD EPYC. Run from the repository root; it flies in a worktree with the patch.
# With a second argument, --sweeps, it flies the 4096-flight sweeps of sweep_*/ instead (about
# 25 min), into the worktree's sweep_*/: scenarios 1 and 3 with the package as it is, scenario 3
# with the cross term on the true velocity in the worktree.
set -euo pipefail
WT=${1:-/tmp/cross_noise}
git worktree add -q --detach "$WT" HEAD
git -C "$WT" apply "$PWD/results/sensitivity/cross_noise/prototype.patch"
cp results/sensitivity/cross_noise/{noise_paths,table}.py "$WT/"
if [ "${2:-}" = "--sweeps" ]; then
    S="python -m tuning.sweep --gains paper --compare results/sensitivity/cross_noise/chain1.3.yaml"
    S="$S --seeds 4096 --horizon 50"
    $S --scenario scenario1 --out "$WT/sweep_scenario1"
    $S --scenario scenario3 --out "$WT/sweep_scenario3"
    (cd "$WT" && CLEAN=cross PYTHONPATH=. $S --scenario scenario3 --out sweep_scenario3_true_cross)
    exit 0
fi
cd "$WT"
R=noise_paths.py
PYTHONPATH=. python $R "as is" 128 all
PYTHONPATH=. python $R "no sensor noise" 128 s3 '{"sensor_noise": false}'
NOISE_MASK=1,1,0,0,1,1,1,1,1,1,1,1 PYTHONPATH=. python $R "no horizontal velocity noise" 128 s3
NOISE_MASK=1,1,1,1,1,1,1,1,1,1,0,1 PYTHONPATH=. python $R "no vertical velocity noise" 128 s3
PYTHONPATH=. python $R "no position noise" 128 s3 '{"noise_std": [0.0, 0.05, 0.005, 0.01]}'
PYTHONPATH=. python $R "no attitude or rate noise" 128 s3 '{"noise_std": [0.02, 0.05, 0.0, 0.0]}'
PYTHONPATH=. python $R "no computation delay" 128 s3 '{"control_delay": 0}'
CLEAN=dob PYTHONPATH=. python $R "DOB on the true state" 128 s3
CLEAN=v2 PYTHONPATH=. python $R "eq (45) on the true velocity" 128 s3
CLEAN=cross PYTHONPATH=. python $R "cross term on the true velocity" 128 s3
CROSS_POLE=40 PYTHONPATH=. python $R "cross term z22 low-passed, 40 rad/s" 128 all
for K in 10 30 100 250; do
    CROSS_K=$K PYTHONPATH=. python $R "cross term on a complementary filter, K = $K" 128 all
done
PYTHONPATH=. python table.py
