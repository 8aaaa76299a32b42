#!/usr/bin/env bash
# A lead on the DOB's estimate (prototype.patch, since put in the package as Gains.dlead,
# docs/dhat_lead.md; the patch applies to the commit it was written on, c9ab27f): the law reads
# d̂ + clip(τ ω (d̂ − q), ±c) in place of d̂, where q is d̂ low-passed at ω, on the channels of
# PRED_MASK (x, y velocity; p, q rates; z velocity, yaw rate). The paper's gains (lead and cross
# weight 1) fly without it. Each variant is one `experiments.sensitivity` run around the headline,
# written to VARIANT.md here with its settings on the first line; the first three took 222 s
# together on the 2-core AMD EPYC. Run from the repository root; it flies in a worktree of c9ab27f
# with the patch. With a second argument, --sweeps, it flies the 4096-flight sweeps of sweep_*/ instead
# (about 10 min), into the worktree's sweep_*/.
set -euo pipefail
HERE=results/sensitivity/dhat_lead
WT=${1:-/tmp/dhat_lead}
git worktree add -q --detach "$WT" c9ab27f
git -C "$WT" apply "$PWD/$HERE/prototype.patch"
cd "$WT"
export PYTHONPATH=.
if [ "${2:-}" = "--sweeps" ]; then
    export PRED_TAU=0.2 PRED_W=20 PRED_MASK=110010 PRED_CLIP=0.3
    for s in scenario1 scenario3; do
        python -m tuning.sweep --gains paper --compare $HERE/chain1.15.yaml --seeds 4096 \
            --horizon 50 --scenario $s --out sweep_$s
    done
    exit 0
fi
variant() {  # NAME TAU W MASK CLIP CHAIN SEEDS
    local out=$HERE/$1.md
    PRED_TAU=$2 PRED_W=$3 PRED_MASK=$4 PRED_CLIP=$5 python -m experiments.sensitivity \
        --gains results/tuning/tuned_gains.yaml --chain "$6" --scenario3 --seeds "$7" --out "$out"
    sed -i "1i PRED_TAU=$2 PRED_W=$3 PRED_MASK=$4 PRED_CLIP=$5\n" "$out"
}
variant off 0 5 110000 inf 1.3 128
variant xy_tau0.2_w5 0.2 5 110000 inf 1.3 128
variant xy_tau0.4_w5 0.4 5 110000 inf 1.3 128
variant xy_tau0.2_w20 0.2 20 110000 inf 1.3 128
variant all_tau0.1_w20 0.1 20 111111 inf 1.3 128
variant z_tau0.1_w20 0.1 20 000010 inf 1.3 128
variant pq_tau0.1_w20 0.1 20 001100 inf 1.3 128
variant z_tau0.2_w5 0.2 5 000010 inf 1.3 128
variant z_tau0.1_w20_clip0.3 0.1 20 000010 0.3 1.3 128
variant xyz_tau0.2_w20_clip0.3 0.2 20 110010 0.3 1.3 128
variant xyz_tau0.2_w20_clip0.1 0.2 20 110010 0.1 1.3 128
variant xyz_tau0.3_w20_clip0.3 0.3 20 110010 0.3 1.1,1.2 128
variant xyz_tau0.2_w20_clip0.3_256 0.2 20 110010 0.3 1.1,1.15 256
cp $HERE/*.md "$OLDPWD/$HERE/"
