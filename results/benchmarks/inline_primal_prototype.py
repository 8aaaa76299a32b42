"""The RK4 step's primal flown inline in the derivative programs too, timed against the committed
code in one process (not kept; docs/speed.md, "Tried and not kept").

    python results/benchmarks/inline_primal_prototype.py VARIANT_SIM_PY [--rounds 5]

VARIANT_SIM_PY is dobjax/sim.py with inline_primal_prototype.patch applied. Its `rk4` (with
`_rk4_inline`, `_rk4_tangent`) replaces `dobjax.sim.rk4` between rounds: forward, committed
value_and_grad and the variant's, 10 s × 64 flights and 50 s × 64 (benchmarks.gradients' loss),
called in turn, each compiled once with the cache off (lower, compile printed).
"""
import argparse
import importlib.util
import os
import time

os.environ.setdefault("DOBJAX_CACHE_DIR", "")
from tuning.io import configure_jax  # noqa: E402

configure_jax()
import jax  # noqa: E402

from benchmarks import gradients as G  # noqa: E402
from benchmarks.throughput import load, machine  # noqa: E402
from dobjax import scenarios, sim  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("variant")
    ap.add_argument("--rounds", type=int, default=5)
    a = ap.parse_args()
    spec = importlib.util.spec_from_file_location("sim_variant", a.variant)
    var = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(var)
    print(machine())
    print("before:", load())
    _, _, gains = scenarios.scenario1()
    base_rk4 = sim.rk4
    for horizon, rounds in ((10.0, a.rounds), (50.0, max(1, a.rounds // 2))):
        keys = jax.random.split(jax.random.PRNGKey(0), 64)
        progs = {}
        for name, fn, rk4 in (("forward", G.loss, base_rk4), ("vg committed", G.loss_and_grad,
                              base_rk4), ("vg variant", G.loss_and_grad, var.rk4)):
            sim.rk4 = rk4
            jax.clear_caches()  # else jit reuses the first trace of fn
            t0 = time.perf_counter()
            low = jax.jit(fn, static_argnums=(2,)).lower(gains, keys, horizon)
            t1 = time.perf_counter()
            exe = low.compile()
            t2 = time.perf_counter()
            progs[name] = exe
            mem = exe.memory_analysis()
            peak = (mem.argument_size_in_bytes + mem.output_size_in_bytes
                    + mem.temp_size_in_bytes) / 2**20
            print(f"{horizon:4.0f} s x 64 {name:13s} lower {t1 - t0:5.2f} s  compile {t2 - t1:5.2f}"
                  f" s  peak {peak:7.1f} MiB", flush=True)
        sim.rk4 = base_rk4
        best = {k: float("inf") for k in progs}
        for r in range(rounds):
            for name, exe in progs.items():
                t0 = time.perf_counter()
                jax.block_until_ready(exe(gains, keys))
                dt = time.perf_counter() - t0
                best[name] = min(best[name], dt)
                print(f"  round {r} {name:13s} {dt:7.3f} s", flush=True)
        f, c, v = best["forward"], best["vg committed"], best["vg variant"]
        print(f"{horizon:4.0f} s x 64 best: forward {f:.3f} s, committed {c:.3f} s"
              f" = {c / f:.2f}x, variant {v:.3f} s = {v / f:.2f}x", flush=True)
        c, v = progs["vg committed"](gains, keys)[1], progs["vg variant"](gains, keys)[1]
        rel = max(float(abs(x - y).max() / (abs(x).max() + 1e-30))
                  for x, y in zip(jax.tree.leaves(c), jax.tree.leaves(v)))
        print(f"  gradients agree to {rel:.1e} (largest difference / largest entry, per field)")
    print("after:", load())


if __name__ == "__main__":
    main()
