"""Second-order command filters H_i(s) = a_i0 / (s² + a_i1 s + a_i0), eqs (34, 41, 52, 59, 68, 74).

A filter's state is (y, ẏ) per channel; it provides the filtered signal y and its derivative ẏ,
which the backstepping law uses instead of differentiating the virtual control.
"""

from __future__ import annotations

from typing import NamedTuple

import jax.numpy as jnp

from dobjax.vec import unstack


class Filter(NamedTuple):
    y: jnp.ndarray  # (2,) filtered signal
    dy: jnp.ndarray  # (2,) its time derivative


def filter_rate(s: Filter, u, a) -> Filter:
    """ÿ = a0 (u − y) − a1 ẏ for input u (..., 2), a (..., 2) = (a0, a1): one filter or a stack."""
    a0, a1 = unstack(a, -1)
    return Filter(s.dy, a0[..., None] * (u - s.y) - a1[..., None] * s.dy)


def at_rest(y0) -> Filter:
    """A filter at equilibrium with output y0."""
    y0 = jnp.asarray(y0)
    return Filter(y0, jnp.zeros_like(y0))
