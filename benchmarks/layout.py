"""What a vector field's layout costs on XLA:CPU: the plant and the controller's model, three ways.

    python -m benchmarks.layout [--batch 512] [--steps 1000] [--rounds 3] [--out FILE]

The same arithmetic, eqs (2–10) and (24–26): Ẋ = plant(X, U, F) + 10⁻³ f(X, U), with U and the
drag force F made from X, stepped by explicit Euler for `--steps` steps inside a `lax.scan`,
vmapped over `--batch` flights on one CPU device (float32):
- **vector**: `dobjax.model.plant` and `dobjax.model.f` as the simulator calls them (arrays of 12
  per flight, `dobjax.vec`'s concatenations);
- **scalars, stacked**: the same equations on scalars, stacked into X (12,) at every step;
- **scalars, tuple state**: the same scalars, with the state carried as a tuple of 12 of them, so
  no step concatenates anything.
Each is timed forward and as value_and_grad of Σ X_final² with respect to X0 (the reverse pass
stores every step). All three must agree to float32 rounding, forward and gradient (checked
before timing). The figures are CPU seconds,
best of 5 calls per round, with the rounds interleaved: the machine's speed drifts by up to 1.6×
within a minute, so only ratios within one round mean anything.

What it showed (docs/speed.md): a concatenation whose entries share costly terms (sin φ, 1/cos θ)
recomputes them per entry, since XLA:CPU fuses each entry's whole expression into the
concatenation; on this small function a state of scalars pays. The whole closed loop written on
scalars did not (a prototype, docs/speed.md): XLA:CPU made three times as many kernels per stage.
"""

from __future__ import annotations

import argparse
import sys
import time

import jax
import jax.numpy as jnp
import numpy as np

from benchmarks.throughput import load, machine
from dobjax import model, scenarios
from dobjax.vec import stack
from tuning.io import check_flags, cli_errors, write_atomic


def plant_scalars(X, U, F, p):
    """Eqs (2–10) on scalars: X, U, F tuples of 12, 4 and 3. Returns Ẋ as a tuple of 12."""
    _, _, vx, vy, phi, th, wp, wq, _, psi, vz, wr = X
    U1, U2, U3, U4 = U
    cf, sf, ct, st, cp, sp = (jnp.cos(phi), jnp.sin(phi), jnp.cos(th), jnp.sin(th),
                              jnp.cos(psi), jnp.sin(psi))
    tt = jnp.tan(th)
    Ix, Iy, Iz = p.I[0], p.I[1], p.I[2]
    return (vx, vy,
            (U1 * (cf * st * cp + sf * sp) + F[0]) / p.m,  # eqs 4–5, R's third column
            (U1 * (cf * st * sp - sf * cp) + F[1]) / p.m,
            wp + sf * tt * wq + cf * tt * wr,  # eq 7
            cf * wq - sf * wr,
            (U2 - (Iz - Iy) * wq * wr) / Ix,  # eqs 8–10
            (U3 - (Ix - Iz) * wr * wp) / Iy,
            vz,
            (sf * wq + cf * wr) / ct,
            (U1 * cf * ct + F[2]) / p.m - p.g,
            (U4 - (Iy - Ix) * wp * wq) / Iz)


def f_scalars(X, U, p):
    """The controller's model f(x, u), eqs (24–26), on scalars. Returns a tuple of 12."""
    _, _, vx, vy, phi, th, wp, wq, _, psi, vz, wr = X
    sf, cf, st, ct, sp, cp = (jnp.sin(phi), jnp.cos(phi), jnp.sin(th), jnp.cos(th),
                              jnp.sin(psi), jnp.cos(psi))
    tt = jnp.tan(th)
    Ix, Iy, Iz = p.I[0], p.I[1], p.I[2]
    w1, w2 = sf, cf * st
    return (vx, vy,
            U[0] * (sp * w1 + cp * w2) / p.m, U[0] * (-cp * w1 + sp * w2) / p.m,
            cf * tt * wr + wp + sf * tt * wq, -sf * wr + cf * wq,
            (Iy - Iz) / Ix * wq * wr + U[1] / Ix, (Iz - Ix) / Iy * wp * wr + U[2] / Iy,
            vz, sf / ct * wq + cf / ct * wr,
            -p.g + cf * ct / p.m * U[0], (Ix - Iy) / Iz * wp * wq + U[3] / Iz)


def inputs(X):
    """U and F from the state (any indexable X): enough to make every term of the fields live."""
    return (X[0] * 0 + 9.0, X[1] * 0.01, X[2] * 0.01, X[3] * 0.01), (X[2] * 0.1, X[3] * 0.1,
                                                                      X[4] * 0.1)


def programs(p, steps: int) -> dict:
    """{name: function of X0 (batch, 12) -> X_final (batch, 12)}, vmapped, not jitted."""
    h = 1e-3

    def vector(X, _):
        U, F = inputs(X)
        return X + h * (model.plant(X, stack(U), stack(F), p) + h * model.f(X, stack(U), p)), None

    def stacked(X, _):
        Xs = tuple(X[i] for i in range(12))
        U, F = inputs(Xs)
        return X + h * (stack(plant_scalars(Xs, U, F, p)) + h * stack(f_scalars(Xs, U, p))), None

    def tupled(X, _):
        U, F = inputs(X)
        return tuple(x + h * (a + h * b) for x, a, b in
                     zip(X, plant_scalars(X, U, F, p), f_scalars(X, U, p))), None

    def scan(body, to, back):
        return jax.vmap(lambda x: back(jax.lax.scan(body, to(x), None, length=steps)[0]))

    same = lambda x: x  # noqa: E731
    return {"vector": scan(vector, same, same),
            "scalars, stacked": scan(stacked, same, same),
            "scalars, tuple state": scan(tupled, lambda x: tuple(x[i] for i in range(12)),
                                         jnp.stack)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.layout",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, default=512, help="flights (default 512)")
    ap.add_argument("--steps", type=int, default=1000, help="scan length (default 1000)")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds (default 3)")
    ap.add_argument("--out", default="", help="also write the report here (default: stdout only)")
    args = ap.parse_args(argv)
    check_flags(args, positive=("batch", "steps", "rounds"))
    _, params, _ = scenarios.scenario1()
    X0 = 0.1 * jax.random.normal(jax.random.PRNGKey(0), (args.batch, 12))
    progs = {}
    for name, fn in programs(params, args.steps).items():
        progs[name, "forward"] = jax.jit(fn)
        progs[name, "value_and_grad"] = jax.jit(jax.value_and_grad(lambda x, f=fn: jnp.sum(f(x)**2)))
    results = {k: jax.tree.map(np.asarray, jax.block_until_ready(fn(X0))) for k, fn in progs.items()}
    for (name, kind), r in results.items():
        ref = results["vector", kind]
        got, want = (r, ref) if kind == "forward" else (r[1], ref[1])  # the gradient
        err = np.max(np.abs(got - want)) / np.max(np.abs(want))
        if not err < (1e-5 if kind == "forward" else 1e-4):  # float32 rounding over the steps
            raise ValueError(f"{name} disagrees with the vector form ({kind}): {err:.1e} relative")
    lines = []

    def say(line):
        print(line, flush=True)
        lines.append(line)

    for line in (machine(), load(), f"{args.batch} flights x {args.steps} steps, one device, "
                 "CPU ms, best of 5 per round; ratio: vector / this"):
        say(line)

    for r in range(args.rounds):
        times = {}
        for key, fn in progs.items():
            best = float("inf")
            for _ in range(5):
                t0 = time.process_time()
                jax.block_until_ready(fn(X0))
                best = min(best, time.process_time() - t0)
            times[key] = best
        for kind in ("forward", "value_and_grad"):
            say(f"round {r + 1}, {kind}: " + ", ".join(
                f"{n} {times[n, kind] * 1e3:.1f} ms ({times['vector', kind] / times[n, kind]:.2f}x)"
                for n, k in times if k == kind))
    say(load())
    if args.out:
        write_atomic(args.out, "\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(cli_errors(main))
