"""Nonlinear disturbance observer, eqs (27–31), with L = L_d B_d⁺ (eq 29)."""

from __future__ import annotations

from dobjax import model
from dobjax.params import Params


def estimate(z, X, Ld, params: Params):
    """d̂ = z + L x = z + L_d B_d⁺ x, eq (27). (6,)"""
    return z + Ld * model.Bd_pinv(X, params)


def rate(dhat, X, U, Ld, params: Params, t=None):
    """ż of eq (27), ż = −L B_d z − L (f(x, u) + B_d L x), from d̂ = z + L x: with L B_d = L_d and
    B_d⁺ B_d = I it is ż = −L_d (d̂ + B_d⁺ f(x, u)). (6,) `t`: the model's `terms(X, params)`, if
    the caller has them.

    Equivalent to d̂' = L_d (d − d̂) (eq 31): each channel is a first-order lag of the true d.
    """
    return -Ld * (dhat + model.Bd_pinv(model.f(X, U, params, t), params))


def initial_state(X0, Ld, params: Params):
    """z(0) such that d̂(0) = 0 (docs/values.md)."""
    return -Ld * model.Bd_pinv(X0, params)
