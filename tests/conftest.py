"""x64 for every test (references are float64) and loud shape bugs."""

import os

import jax
import pytest

from tuning.io import xla_flags

# No persistent compilation cache in tests: command lines run in-process here and their
# `tuning.io.configure_jax` would switch it on for the rest of the session (subprocesses inherit
# this too). A test run then depends on nothing left by an earlier one; and a cache write
# segfaulted once inside a test session (jax 0.10.2, CPU, x64) while other processes used it.
os.environ["DOBJAX_CACHE_DIR"] = ""

jax.config.update("jax_enable_x64", True)
jax.config.update("jax_numpy_rank_promotion", "raise")
# One CPU device, as JAX starts by default: command lines run in-process here, and their
# `tuning.io.configure_jax` would otherwise start one per core for the whole session.
jax.config.update("jax_num_cpu_devices", 1)
# The XLA:CPU flags of the command lines, for the whole session (JAX has not started yet).
xla_flags()

# The longest files (`--durations`, in the tree), handed out first: with `--dist loadfile` a long
# file handed out last keeps one worker busy while the other has nothing left to run.
LONGEST_FIRST = ("test_tuning.py", "test_curvature.py", "test_tuning_sharding.py",
                 "test_gradient_vs_cmaes.py", "test_tuning_cli.py", "test_sweep.py", "test_sim.py")


def pytest_collection_modifyitems(items):
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable: the rest in order


@pytest.fixture(autouse=True, scope="module")
def _free_compiled_programs():
    """Drop JAX's compiled programs after each test file. Every XLA CPU executable holds its own
    memory mappings, and a worker that keeps the programs of a few hundred tests passes the
    kernel's limit (vm.max_map_count, 65530 here: 27 tests left 12 k); XLA then aborts inside
    the next compile, with no message."""
    yield
    jax.clear_caches()
