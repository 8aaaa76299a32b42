"""tuning.programs: a traced program kept on disk is found by a second process, which then traces
nothing, and gives `jax.jit`'s results bit for bit; a new static argument, a damaged file or the
compilation cache turned off behave as `jax.jit` does."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tuning import programs

ROOT = Path(__file__).resolve().parents[1]

# Run as a command would be: configure_jax reads DOBJAX_CACHE_DIR. Tracing prints "traced".
SCRIPT = """
import sys
import jax, jax.numpy as jnp, numpy as np
from dobjax.params import paper_gains
from tuning import io, programs

io.configure_jax()

def f(g, key, n):
    print("traced", flush=True)
    x = jax.random.normal(key, (3,)) * g.k[0] + g.eps
    return {"v": jnp.sum(x) * n, "g": g._replace(k=g.k * n)}

g = paper_gains()._replace(eps=0.2)  # eps a Python float: weakly typed
n = int(sys.argv[1])
a = programs.cached_jit(f, static_argnums=(2,))(g, jax.random.key(1), n)
print("---", flush=True)
b = jax.jit(f, static_argnums=2)(g, jax.random.key(1), n)
same = all(np.array_equal(x, y) for x, y in zip(jax.tree.leaves(a), jax.tree.leaves(b)))
print("equal" if same else "differ", type(a["g"]).__name__, jax.tree.structure(a) == jax.tree.structure(b))
"""


def run(tmp_path, n: int, cache: str):
    script = tmp_path / "prog.py"
    script.write_text(SCRIPT)
    env = dict(os.environ, DOBJAX_CACHE_DIR=cache, PYTHONPATH=str(ROOT))
    proc = subprocess.run([sys.executable, str(script), str(n)], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    before, after = proc.stdout.split("---\n")
    return before.count("traced"), after.splitlines()[-1]


@pytest.mark.slow
def test_a_second_process_traces_nothing_and_matches_jit_bit_for_bit(tmp_path):
    cache = tmp_path / "cache"
    assert run(tmp_path, 3, str(cache)) == (1, "equal Gains True")  # exported, stored
    kept = list((cache / programs.FOLDER).glob("*.bin"))
    assert len(kept) == 1
    assert run(tmp_path, 3, str(cache)) == (0, "equal Gains True")  # loaded: no tracing
    assert run(tmp_path, 4, str(cache)) == (1, "equal Gains True")  # new static argument
    assert len(list((cache / programs.FOLDER).glob("*.bin"))) == 2
    kept[0].write_bytes(b"damaged")
    assert run(tmp_path, 3, str(cache)) == (1, "equal Gains True")  # traced again, rewritten
    assert run(tmp_path, 3, str(cache)) == (0, "equal Gains True")


def test_with_the_compilation_cache_off_it_is_jit(tmp_path):
    assert run(tmp_path, 3, "") == (1, "equal Gains True")
    assert not any(tmp_path.rglob("*.bin"))


def test_a_closure_is_refused():
    n = 3

    def f(x):
        return x * n

    with pytest.raises(TypeError, match="closure"):
        programs.cached_jit(f)


def test_the_key_covers_static_arguments_shapes_and_dtypes():
    import jax.numpy as jnp

    x = [jnp.zeros(3, jnp.float32)]
    base = programs.program_key("f", (1,), "T", x)
    assert base == programs.program_key("f", (1,), "T", [jnp.ones(3, jnp.float32)])
    for other in (programs.program_key("g", (1,), "T", x),
                  programs.program_key("f", (2,), "T", x),
                  programs.program_key("f", (1,), "U", x),
                  programs.program_key("f", (1,), "T", [jnp.zeros(4, jnp.float32)]),
                  programs.program_key("f", (1,), "T", [jnp.zeros(3, jnp.int32)])):
        assert other != base
