"""`tuning.io.configure_jax`, run by every command line: compilation cache and CPU devices."""

import json
import os
import subprocess
import sys
from pathlib import Path

PROBE = r"""
import json, os, jax
from tuning.io import cli_errors
cli_errors(lambda: print(json.dumps(dict(cache=jax.config.jax_compilation_cache_dir,
                                         devices=jax.local_device_count(),
                                         flags=os.environ.get("XLA_FLAGS")))))
"""


def _probe(**env):
    root = Path(__file__).parents[1]
    full = {k: v for k, v in os.environ.items()
            if k not in ("DOBJAX_CACHE_DIR", "JAX_NUM_CPU_DEVICES", "XLA_FLAGS")}
    full.update(env, JAX_PLATFORMS="cpu", HOME=env.get("HOME", os.environ.get("HOME", "/")),
                PYTHONPATH=os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")]))
    proc = subprocess.run([sys.executable, "-c", PROBE], env=full, capture_output=True, text=True,
                          timeout=600, cwd=root)  # hangs only: a loaded JAX starts in 100 s
    assert proc.returncode == 0, proc.stderr[-2000:]
    return json.loads(proc.stdout.strip().splitlines()[-1])


def test_cache_defaults_to_home_and_follows_the_environment(tmp_path):
    assert _probe(HOME=str(tmp_path))["cache"] == str(tmp_path / ".cache" / "dobjax" / "jax")
    assert _probe(DOBJAX_CACHE_DIR=str(tmp_path / "c"))["cache"] == str(tmp_path / "c")
    assert _probe(DOBJAX_CACHE_DIR="")["cache"] is None


def test_one_cpu_device_per_core_unless_the_user_chose():
    assert _probe()["devices"] == len(os.sched_getaffinity(0))
    assert _probe(JAX_NUM_CPU_DEVICES="3")["devices"] == 3
    assert _probe(XLA_FLAGS="--xla_force_host_platform_device_count=1")["devices"] == 1


def test_cpu_flags_are_added_unless_the_user_set_them():
    assert _probe()["flags"] == "--xla_cpu_use_fusion_emitters=false"
    mine = "--xla_force_host_platform_device_count=1 --xla_cpu_use_fusion_emitters=true"
    assert _probe(XLA_FLAGS=mine)["flags"] == mine
