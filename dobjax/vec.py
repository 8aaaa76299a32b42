"""Small-vector algebra for the closed loop, which is written per flight and vmapped over flights.

On XLA:CPU three jax.numpy idioms cost more there than their arithmetic (benchmarks/throughput.py;
README, Speed):
- `jnp.stack` (and `jnp.array` of a list of traced values) of batched entries puts the batch axis
  after the stacked one, where every other op keeps it first. The two layouts meet in transposes
  and copies, and XLA computes some fusions twice, once per layout. `stack` concatenates
  instead, so the batch axis stays first everywhere.
- `.at[rows].set` is a scatter of its own; `place` builds the vector from slices and zero
  blocks, which fuse with their neighbours. Reading rows stays a gather (`X[rows]`): its reverse
  is one scatter-add, where slices would each transpose to a zero-padded array (value_and_grad
  ran 1.2× slower with them).
- `A @ x` on a 2 × 2 matrix per flight is a library call at every evaluation; `mv`, `mtv` and
  `mm` are elementwise.
"""

from __future__ import annotations

import itertools

import jax.numpy as jnp


def stack(xs):
    """jnp.stack(xs) along a new first axis, as a concatenation (the batch axis stays first)."""
    return jnp.concatenate([jnp.expand_dims(jnp.asarray(x), 0) for x in xs])


def array(rows):
    """A small matrix from a list of rows of scalars (`jnp.array([[a, b], [c, d]])`), by `stack`."""
    return stack([stack(row) for row in rows])


def place(values, rows, n: int):
    """The vector (n,) with `values` at `rows` and zeros elsewhere, without a scatter: runs of
    consecutive entries of `values` and blocks of zeros, concatenated."""
    where = {int(r): i for i, r in enumerate(rows)}
    parts = []
    for shift, run in itertools.groupby(range(n), lambda i: where[i] - i if i in where else None):
        run = list(run)
        parts.append(jnp.zeros(len(run), values.dtype) if shift is None
                     else values[run[0] + shift:run[-1] + shift + 1])
    return jnp.concatenate(parts)


def mv(A, x):
    """A x for a small matrix A (n, m) and x (m,): the sum of x's scaled columns."""
    return sum(A[:, j] * x[j] for j in range(A.shape[1]))


def mtv(A, x):
    """Aᵀ x for a small matrix A (m, n) and x (m,): the sum of A's scaled rows (no transpose)."""
    return sum(A[i] * x[i] for i in range(A.shape[0]))


def mm(A, B):
    """A B for small matrices A (n, m), B (m, p): the sum of outer products of A's columns and
    B's rows."""
    return sum(A[:, j, None] * B[j][None, :] for j in range(A.shape[1]))
