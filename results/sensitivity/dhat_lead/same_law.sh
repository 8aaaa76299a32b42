#!/usr/bin/env bash
# The package's lead on d̂ (Gains.dlead) against the prototype patch it came from: one 4 s
# scenario-3 flight (failure at 1 s, turbulence key 3) of chain1.15.yaml with tau 0.2 s on x, y, z,
# omega 20, clip 0.3, flown in float64 by the patched commit c9ab27f and by this tree; prints the
# largest difference in X [m, rad]. Run from the repository root: bash THIS [WORKTREE]
set -euo pipefail
HERE=results/sensitivity/dhat_lead
WT=${1:-/tmp/dhat_lead_same}
OUT=$(mktemp -d)
git worktree add -q --detach "$WT" c9ab27f
git -C "$WT" apply "$PWD/$HERE/prototype.patch"
fly='
import sys, jax, numpy as np
jax.config.update("jax_enable_x64", True)
from dobjax import scenarios, simulate
from tuning.gains_io import load_gains
g = load_gains(sys.argv[1])
if sys.argv[3] == "package":
    g = g._replace(dlead=np.array([0.2, 0.2, 0, 0, 0.2, 0]), dlead_w=20.0, dlead_clip=0.3)
cfg, p, _ = scenarios.get("scenario3", horizon=4.0, disc="sat", t_fail=1.0)
np.save(sys.argv[2], np.asarray(simulate(cfg, p, g, jax.random.key(3)).X))
'
(cd "$WT" && PRED_TAU=0.2 PRED_W=20 PRED_MASK=110010 PRED_CLIP=0.3 PYTHONPATH=. \
    python -c "$fly" "$OLDPWD/$HERE/chain1.15.yaml" "$OUT/prototype.npy" prototype)
python -c "$fly" "$HERE/chain1.15.yaml" "$OUT/package.npy" package
python -c "import sys, numpy as np; a, b = (np.load(f'$OUT/{n}.npy') for n in ('prototype', 'package'));
print(f'largest |X_package - X_prototype| over the flight: {np.abs(a - b).max():.2e}')"
git worktree remove --force "$WT"
