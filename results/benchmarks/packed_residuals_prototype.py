"""Prototype, not kept (docs/speed.md, "Tried and not kept"): the reverse pass of one logged block
with each RK4 stage's residuals stored, packed, against `jax.vjp` of the block with each stage
under `jax.checkpoint` (recomputed in the reverse pass, as `fold` differentiates it).

    JAX_NUM_CPU_DEVICES=1 DOBJAX_CACHE_DIR= python results/benchmarks/packed_residuals_prototype.py 32

The packed variant is a `custom_vjp` of the block. Its backward pass flies the block again,
taking `jax.vjp` of the vector field at each of its 40 stages (10 steps × 4), and keeps each
pullback's residuals (its pytree leaves) as one concatenated vector per stage: one stored array
per stage instead of one per intermediate. It then runs the RK4 adjoint backwards, rebuilding each
stage's pullback from its vector, so no stage is recomputed. Timed as `benchmarks.gradients
--per-block` times its programs (`block_programs`: 30 blocks of scenario 1, tanh, B flights
vmapped; ms per block, best of 3), with the kernels per loop body (`kernel_census`).
"""

import sys
import time

from tuning.io import configure_jax

configure_jax()

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402
import numpy as np  # noqa: E402

from benchmarks.gradients import block_programs, kernel_census  # noqa: E402
from benchmarks.throughput import machine  # noqa: E402
from dobjax import scenarios, sim  # noqa: E402

B, BLOCKS = int(sys.argv[1]), 30
programs, (gains, s0) = block_programs(B, BLOCKS)
cfg, params, _ = scenarios.scenario1(horizon=1.0, disc="tanh")
TABLEAU = jnp.asarray(sim.RK4_TABLEAU)
LAYOUT = {}  # the pullback's tree and leaf shapes, static, from the trace


def field(g, y):
    return sim.vector_field(0.0, y, jnp.zeros(3), 0.0, cfg, params, g, params)[0]


def axpy(a, x, y):
    return jax.tree.map(lambda xi, yi: yi + a * xi, x, y)


def floating(dtype) -> bool:
    return jnp.issubdtype(dtype, jnp.floating)


def stage(g, y):
    """ẏ and the pullback's residuals: (floats packed in one vector, the few others)."""
    k, pull = jax.vjp(field, g, y)
    leaves, LAYOUT["tree"] = jax.tree_util.tree_flatten(pull)
    LAYOUT["leaves"] = [(x.shape, x.dtype) for x in leaves]
    packed = jnp.concatenate([jnp.ravel(x) for x in leaves if floating(x.dtype)])
    return k, (packed, [x for x in leaves if not floating(x.dtype)])


def pullback(packed, others):
    leaves, at, rest = [], 0, iter(others)
    for shape, dtype in LAYOUT["leaves"]:
        if floating(dtype):
            n = int(np.prod(shape))
            leaves.append(packed[at:at + n].reshape(shape))
            at += n
        else:
            leaves.append(next(rest))
    return jax.tree_util.tree_unflatten(LAYOUT["tree"], leaves)


def plain(g, x):
    def step(y, _):
        return sim.rk4(lambda t, y_: field(g, y_), 0.0, y, cfg.dt), None
    return jax.lax.scan(step, x, None, length=cfg.log_every)[0]


def record(g, x):
    """The block again, each stage's residuals kept: (10, 4, …)."""
    def step(y0, _):
        def one(carry, cb):
            incr, k = carry
            k, res = stage(g, axpy(cb[0] * cfg.dt, k, y0))
            return (axpy(cb[1], k, incr), k), res
        zero = jax.tree.map(jnp.zeros_like, y0)
        (incr, _), res = jax.lax.scan(one, (zero, zero), TABLEAU)
        return axpy(cfg.dt, incr, y0), res
    return jax.lax.scan(step, x, None, length=cfg.log_every)[1]


def adjoint(g, res, y_bar):
    """RK4's adjoint, step by step and stage by stage backwards: (ḡ, x̄)."""
    def step(carry, res_step):
        y_bar, g_bar = carry

        def one(c, inp):
            k_in_bar, y0_bar, g_bar = c
            (packed, others), (c_i, b_i) = inp
            dg, dy = pullback(packed, others)(axpy(b_i * cfg.dt, y_bar, k_in_bar))
            return (jax.tree.map(lambda a: c_i * cfg.dt * a, dy), axpy(1.0, dy, y0_bar),
                    axpy(1.0, dg, g_bar)), None
        zero = jax.tree.map(jnp.zeros_like, y_bar)
        (_, y0_bar, g_bar), _ = jax.lax.scan(one, (zero, y_bar, g_bar), (res_step, TABLEAU),
                                             reverse=True)
        return (y0_bar, g_bar), None
    (x_bar, g_bar), _ = jax.lax.scan(step, (y_bar, jax.tree.map(jnp.zeros_like, g)), res,
                                     reverse=True)
    return g_bar, x_bar


packed_block = jax.custom_vjp(plain)
packed_block.defvjp(lambda g, x: (plain(g, x), (g, x)),
                    lambda gx, y_bar: adjoint(gx[0], record(*gx), y_bar))


def vmapped(g, s):
    return jax.vmap(packed_block, in_axes=(None, 0))(g, s)


def packed_reverse(g, s):  # as block_programs' "vjp" programs
    def body(carry, _):
        x, acc = carry
        out, pull = jax.vjp(vmapped, g, x)
        dg, dx = pull(out)
        return (jax.tree.map(lambda a: 1e-3 * a, dx), jax.tree.map(jnp.add, acc, dg)), None
    return jax.lax.scan(body, (s, jax.tree.map(jnp.zeros_like, g)), None, length=BLOCKS)[0]


def one_block(fn):
    """Cotangents of (gains, start states) for one fixed cotangent on one block's end state."""
    out, pull = jax.vjp(fn, gains, s0)
    ct = jax.tree.map(lambda o: jnp.cos(jnp.arange(o.size, dtype=o.dtype).reshape(o.shape)), out)
    return jax.tree.leaves(jax.jit(pull)(ct))


print(machine())
times, census = {}, {}
for name, fn in {"forward": programs["forward"], "vjp remat": programs["vjp remat"],
                 "vjp packed": packed_reverse}.items():
    t0 = time.perf_counter()
    exe = jax.jit(fn).lower(gains, s0).compile()
    compile_s = time.perf_counter() - t0
    jax.block_until_ready(exe(gains, s0))
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        jax.block_until_ready(exe(gains, s0))
        best = min(best, time.perf_counter() - t0)
    times[name] = best / BLOCKS
    print(f"B = {B}, {name:10s}: {1e3 * times[name]:6.2f} ms per block = "
          f"{times[name] / times['forward']:.2f}x forward (compile {compile_s:.1f} s); kernels per "
          f"loop body: {[sum(c.values()) for c in kernel_census(exe.as_text())][:3]}")
ref = one_block(jax.vmap(plain, in_axes=(None, 0)))
packed = one_block(vmapped)
print(f"residuals per stage: {len(LAYOUT['leaves'])} leaves, "
      f"{sum(int(np.prod(s)) for s, d in LAYOUT['leaves'] if floating(d))} floats per flight; "
      "cotangents packed vs plain jax.vjp, max |diff| / max |ref| = "
      + f"{max(float(jnp.max(jnp.abs(a - b)) / jnp.max(jnp.abs(a))) for a, b in zip(ref, packed)):.1e}")
