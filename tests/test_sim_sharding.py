"""simulate_batch splits the batch over local devices: float32, 2 CPU devices == 1 to rounding.

Run in a fresh interpreter, since the CPU device count is fixed when JAX starts (and this test
process runs in float64).
"""

import json
import os
import subprocess
import sys
from pathlib import Path

SCRIPT = r"""
import json
import jax
import numpy as np
from dobjax import scenarios, simulate_batch

assert jax.device_count() == 2 and not jax.config.jax_enable_x64
cfg, params, gains = scenarios.scenario1(horizon=1.0, t_fail=0.5)
keys = jax.random.split(jax.random.PRNGKey(0), 5)  # odd: padded to 6 over 2 devices
masses = np.array([2.0, 2.25, 2.4, 2.6, 2.1])
batched = params._replace(**{n: np.stack([np.asarray(v, float)] * 5) for n, v in
                             params._asdict().items()})._replace(m=masses)
split = simulate_batch(cfg, batched, gains, keys, batched_params=True)  # keys, Params split
one = simulate_batch(cfg, batched, gains, keys, batched_params=True, devices=jax.devices()[:1])
rel = {f: float(np.max(np.abs(np.asarray(getattr(split, f), float)
                              - np.asarray(getattr(one, f), float)))
                / max(1.0, float(np.max(np.abs(np.asarray(getattr(one, f), float))))))
       for f in ("X", "U", "U_applied", "d", "dhat", "wind")}
out = dict(rel=rel, shape=list(split.X.shape), dtype=str(split.X.dtype),
           devices=len(split.X.sharding.device_set), diverged=np.asarray(split.diverged).tolist(),
           seeds_differ=float(np.abs(np.asarray(one.X[0]) - np.asarray(one.X[1])).max()))
print(json.dumps(out))
"""


def test_float32_batch_split_over_two_devices_equals_one_device_to_rounding():
    env = dict(os.environ, XLA_FLAGS="--xla_force_host_platform_device_count=2",
               JAX_PLATFORMS="cpu", JAX_ENABLE_X64="0")
    root = Path(__file__).parents[1]
    env["PYTHONPATH"] = os.pathsep.join([str(root), env.get("PYTHONPATH", "")])
    proc = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True,
                          text=True, timeout=300, cwd=root)
    assert proc.returncode == 0, proc.stderr[-2000:]
    r = json.loads(proc.stdout.strip().splitlines()[-1])
    assert r["shape"] == [5, 101, 12] and r["dtype"] == "float32" and r["devices"] == 2, r
    assert r["diverged"] == [False] * 5
    # float32 rounding carried by a closed loop over 1 s (eps32 = 1.2e-7) ...
    assert max(r["rel"].values()) < 1e-5, r["rel"]
    # ... far below what a different seed (and mass) changes
    assert r["seeds_differ"] > 1e-3, r
