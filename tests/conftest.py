"""x64 for every test (references are float64) and loud shape bugs."""

import jax

jax.config.update("jax_enable_x64", True)
jax.config.update("jax_numpy_rank_promotion", "raise")
# One CPU device, as JAX starts by default: command lines run in-process here, and their
# `tuning.io.configure_jax` would otherwise start one per core for the whole session.
jax.config.update("jax_num_cpu_devices", 1)
