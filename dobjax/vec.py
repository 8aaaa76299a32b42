"""Small-vector algebra for the closed loop, which is written per flight and vmapped over flights.

On XLA:CPU three jax.numpy idioms cost more there than their arithmetic (benchmarks/throughput.py;
docs/speed.md):
- `jnp.stack` (and `jnp.array` of a list of traced values) of batched entries puts the batch axis
  after the stacked one, where every other op keeps it first. The two layouts meet in transposes
  and copies, and XLA computes some fusions twice, once per layout. `stack` concatenates
  instead, so the batch axis stays first everywhere.
- `.at[rows].set` is a scatter of its own; `place` builds the vector from the pieces of one
  split and zero blocks, which fuse with their neighbours. Reading rows stays a gather
  (`X[rows]`): its reverse is one scatter-add, where slices would each transpose to a
  zero-padded array (value_and_grad ran 1.2× slower with them).
- Reading entries one at a time (`x[0]`, `x[1]`, `A[:, j]`) is a slice each, and in reverse mode
  each slice's adjoint is a zero-padded copy of x: a kernel of its own, 136 of the 255 kernels of
  a reverse RK4 stage. `unstack` reads them all with one `lax.split`, whose adjoint is one
  concatenation (the stage fell to 188 kernels and value_and_grad ran 1.2–1.7× faster).
- `A @ x` on a 2 × 2 matrix per flight is a library call at every evaluation; `mv`, `mtv` and
  `mm` are elementwise.
- XLA's fusion pass counts sin, cos and tan as cheap, so it computes them again inside every
  fusion that reads them: a closed-loop evaluation of scenario 1 ran 19 sines, 24 cosines and 4
  tangents of three angles. `once` reads such values back from a gather of their stack, which
  the pass does not duplicate: each is computed once (3, 3 and 1),
  and simulate_batch ran 1.34× faster (`model.trig`).
"""

from __future__ import annotations

import itertools

import jax.numpy as jnp
import numpy as np
from jax import lax


def stack(xs):
    """jnp.stack(xs) along a new first axis, as a concatenation (the batch axis stays first)."""
    return jnp.concatenate([jnp.expand_dims(jnp.asarray(x), 0) for x in xs])


def unstack(x, axis: int = 0):
    """The entries of x along `axis` as a tuple (`tuple(x)` for axis 0), by one `lax.split`: in
    reverse mode their cotangents are put back together by one concatenation."""
    return tuple(jnp.squeeze(p, axis) for p in lax.split(x, (1,) * x.shape[axis], axis=axis))


def once(xs):
    """The values xs unchanged, read back from one gather of their stack: XLA computes each of
    them once, not again in every fusion that reads it (see above)."""
    return unstack(stack(xs)[np.arange(len(xs))])


def array(rows):
    """A small matrix from a list of rows of scalars (`jnp.array([[a, b], [c, d]])`), by `stack`."""
    return stack([stack(row) for row in rows])


def place(values, rows, n: int):
    """The vector (n,) with `values` at `rows` and zeros elsewhere, without a scatter: runs of
    consecutive entries of `values` and blocks of zeros, concatenated."""
    where = {int(r): i for i, r in enumerate(rows)}
    runs = []  # (first entry of values or None for zeros, length), in the order of the output
    for shift, run in itertools.groupby(range(n), lambda i: where[i] - i if i in where else None):
        run = list(run)
        runs.append((None if shift is None else run[0] + shift, len(run)))
    starts = sorted((start, size) for start, size in runs if start is not None)
    pieces = dict(zip((start for start, _ in starts),
                      lax.split(values, [size for _, size in starts]), strict=True))
    return jnp.concatenate([jnp.zeros(size, values.dtype) if start is None else pieces[start]
                            for start, size in runs])


def mv(A, x):
    """A x for a small matrix A (n, m) and x (m,): the sum of x's scaled columns."""
    return sum(c * xj for c, xj in zip(unstack(A, 1), unstack(x), strict=True))


def mtv(A, x):
    """Aᵀ x for a small matrix A (m, n) and x (m,): the sum of A's scaled rows (no transpose)."""
    return sum(r * xi for r, xi in zip(unstack(A), unstack(x), strict=True))


def mm(A, B):
    """A B for small matrices A (n, m), B (m, p): the sum of outer products of A's columns and
    B's rows."""
    return sum(c[:, None] * r[None, :] for c, r in zip(unstack(A, 1), unstack(B), strict=True))
