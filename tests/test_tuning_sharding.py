"""The tuner's training flights are split over the local devices (`dobjax.sim.over_devices`):
float32, the loss and its gradient on 2 CPU devices equal 1 device's to rounding, a program
split over 2 devices is kept and called by `tuning.programs` as a one-device one is, and the
tuner's step programs compile once though θ comes back from each step on both devices.

Each run is a fresh interpreter, since the CPU device count is fixed when JAX starts (and this
test process runs in float64 on one device).
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]

# The tuner's own value_and_grad (`optimize.make_value_and_grad`, a `programs.cached_jit`) on 4
# training flights of scenario 3 (sensor noise, motor limits, rotor lag: every code path).
SCRIPT = r"""
import json, pathlib
import jax, numpy as np
from tuning import io, optimize

io.configure_jax()
args = optimize.parse_args(["--scenario", "scenario3", "--seeds", "4", "--horizon", "1.5",
                            "--settle", "0.5", "--law", "sat", "--tune-filters"])
_, cc, cfgs, problems, _, base = optimize.setup(args)
vg = optimize.make_value_and_grad(cfgs, cc, base, "reverse")
(val, aux), grad = vg(optimize.to_theta(base, True), problems)
cache = jax.config.jax_compilation_cache_dir
kept = list((pathlib.Path(cache) / "programs").glob("*.bin")) if cache else []
print(json.dumps(dict(devices=jax.local_device_count(), x64=jax.config.jax_enable_x64,
                      loss=float(val), kept=len(kept),
                      grad={k: np.asarray(v, float).ravel().tolist() for k, v in grad.items()})))
"""


def run(devices: int, cache: str) -> dict:
    env = dict(os.environ, XLA_FLAGS=f"--xla_force_host_platform_device_count={devices}",
               JAX_PLATFORMS="cpu", JAX_ENABLE_X64="0", DOBJAX_CACHE_DIR=cache)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")])
    proc = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True,
                          text=True, timeout=600, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_loss_and_gradient_on_two_devices_equal_one_device_to_rounding(tmp_path):
    one = run(1, "")
    two = run(2, str(tmp_path / "cache"))  # kept on disk and called as a 2-device program
    assert (one["devices"], two["devices"], one["x64"], two["x64"]) == (1, 2, False, False)
    assert (one["kept"], two["kept"]) == (0, 2)  # the paper's reference and value_and_grad
    assert abs(two["loss"] - one["loss"]) <= 1e-5 * abs(one["loss"])
    for name, g in one["grad"].items():
        g, h = np.asarray(g), np.asarray(two["grad"][name])
        # float32 rounding carried through a 1.5 s closed loop and its reverse pass ...
        np.testing.assert_allclose(h, g, rtol=1e-4, atol=1e-4 * np.max(np.abs(g)), err_msg=name)
    # ... far below the gradient itself
    assert max(np.max(np.abs(g)) for g in one["grad"].values()) > 1e-3


# Three safeguarded steps of each method with the cache off: θ starts on the host and comes back
# from each step committed to the devices its flights are split over (`dobjax.sim.split_devices`:
# 2 of 2 for 2 flights, 3 of 4 for 3). After LM, the CMA-ES study's forward pass and Jacobian
# (`experiments.study`) on the same flights call the same programs again.
STEPS = r"""
import json, sys
import jax
from tuning import curvature, io, optimize

io.configure_jax()
compiled = {}
for name in sys.argv[2:]:
    args = optimize.parse_args(["--seeds", sys.argv[1], "--horizon", "1", "--settle", "0.5",
                                "--optimizer", name])
    _, cc, cfgs, problems, _, base = optimize.setup(args)
    method = optimize.make_method(args, cfgs, cc, base, problems)
    tree = optimize.start(method, optimize.to_theta(base, False), args.seeds)
    meta = dict(step=0, history=[], best=None, scale=1.0)
    for _ in range(3):
        tree, meta = optimize.descent_step(tree, meta, method.vg, method.update, problems)
    jitted = {"adam": {"value_and_grad": optimize._reverse.jitted, "update": method.update},
              "lbfgs": {"value": curvature.value, "direction": curvature._direction,
                        "value_and_grad": optimize._reverse.jitted},  # the line search's too
              "lm": {"value": curvature.value, "normal_equations": curvature.normal_equations,
                     "step": curvature._lm_step}}[name]
    compiled.update({f"{name} {k}": f for k, f in jitted.items()})
if "lm" in sys.argv[2:]:  # the study's calls on the same flights, from a θ made on the host
    from experiments.study import cli as study, diagnostics, problem
    n = int(sys.argv[1])
    p = problem.make(problem.tuner_args(["scenario1"], 1.0, 0.5, n, n, 0, False))
    study.Fns(p).forward(p.x0)
    diagnostics.normal_equations(p, p.x0)
compiled = {k: f._cache_size() for k, f in compiled.items()}
print(json.dumps(dict(devices=len(tree[0]["k"].sharding.device_set), compiled=compiled)))
"""


@pytest.mark.parametrize("devices, flights, methods, split", [(2, 2, ["adam", "lbfgs", "lm"], 2),
                                                              (4, 3, ["adam"], 3)])
def test_each_step_program_compiles_once_on_the_devices_its_flights_use(devices, flights,
                                                                        methods, split):
    env = dict(os.environ, XLA_FLAGS=f"--xla_force_host_platform_device_count={devices}",
               JAX_PLATFORMS="cpu", JAX_ENABLE_X64="0", DOBJAX_CACHE_DIR="")
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), env.get("PYTHONPATH", "")])
    proc = subprocess.run([sys.executable, "-c", STEPS, str(flights), *methods], env=env,
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr[-3000:]
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert out["devices"] == split  # θ is where the flights are
    assert out["compiled"] == {k: 1 for k in out["compiled"]}, out["compiled"]
    assert len(out["compiled"]) == 2 + 3 * ("lbfgs" in methods) + 3 * ("lm" in methods)
