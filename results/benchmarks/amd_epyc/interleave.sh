#!/usr/bin/env bash
# value_and_grad at 10 s x 64 on the code before the thrust's effectiveness estimate (79334ae, a
# worktree) and on today's, interleaved, two rounds, the compilation cache off. Output:
# interleave.txt. Run from the repository root: bash results/benchmarks/amd_epyc/interleave.sh
set -u
old=$(mktemp -d)
git worktree add -q "$old/wt" 79334ae
for r in 1 2; do
  for d in "$old/wt" "$PWD"; do
    echo "== round $r: $( (cd "$d" && git log --oneline -1 | cut -c1-7) )"
    (cd "$d" && DOBJAX_CACHE_DIR= python -m benchmarks.gradients --sizes 10x64 --repeat 3 --out '' \
        2>&1 | grep -E "value_and_grad|forward")
  done
done
git worktree remove --force "$old/wt"
