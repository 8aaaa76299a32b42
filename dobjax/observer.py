"""Nonlinear disturbance observer, eqs (27–31), with L = L_d B_d⁺ (eq 29)."""

from __future__ import annotations

from dobjax import model
from dobjax.params import Params


def estimate(z, X, Ld, params: Params):
    """d̂ = z + L x = z + L_d B_d⁺ x, eq (27). (6,)"""
    return z + Ld * model.Bd_pinv(X, params)


def rate(z, X, U, Ld, params: Params):
    """ż = −L B_d z − L (f(x, u) + B_d L x) with L B_d = L_d, eq (27). (6,)

    Equivalent to d̂' = L_d (d − d̂) (eq 31): each channel is a first-order lag of the true d.
    """
    Lx = Ld * model.Bd_pinv(X, params)
    return -Ld * z - Ld * model.Bd_pinv(model.f(X, U, params) + model.Bd(Lx, params), params)


def initial_state(X0, Ld, params: Params):
    """z(0) such that d̂(0) = 0 (docs/values.md)."""
    return -Ld * model.Bd_pinv(X0, params)
