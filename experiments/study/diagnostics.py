"""Why a method wins: the curvature of the loss and the noise of its gradient.

- conditioning: the eigenvalues of JᵀJ (the Gauss–Newton Hessian / 2 of ‖r‖², `tuning.curvature`)
  at a point; κ = λ_max / λ_min, and `n_stiff`: how many directions carry curvature above
  10⁻⁶ λ_max;
- gradient spread: the reverse-mode gradient at the paper's gains on three draws of the training
  flights (`--seed` s, s+1, s+2): relative spread ‖g_s − ḡ‖ / ‖ḡ‖ and the smallest pairwise
  cosine. A gradient that changes direction with the draw is a noisy descent direction.
"""

from __future__ import annotations

import argparse

import numpy as np
from jax.flatten_util import ravel_pytree

from tuning import curvature, optimize


def normal_equations(p, x):
    """JᵀJ of the training residuals at the flattened point x (LM's compiled program)."""
    _, A, _, _ = curvature.normal_equations(p.obj, p.theta(x), p.train, p.base)
    return np.asarray(A)


def conditioning(p, x) -> dict:
    ev = np.linalg.eigvalsh(normal_equations(p, x))
    top = float(ev[-1])
    return dict(eig_max=top, eig_min=float(ev[0]),
                kappa=float(top / ev[0]) if ev[0] > 0 else None,
                n_stiff=int(np.sum(ev > 1e-6 * top)), eigenvalues=ev.tolist())


def gradient_spread(p, draws: int = 3) -> dict:
    """Gradients at x0 on `draws` training-flight draws (seed s, s+1, …)."""
    vg = optimize.make_value_and_grad(p.cfgs, p.cc, p.base, "reverse")
    theta = p.theta(p.x0)
    gs = []
    for k in range(draws):
        train = p.train if k == 0 else optimize.setup(
            argparse.Namespace(**dict(vars(p.args), seed=p.args.seed + k)))[3]
        gs.append(np.asarray(ravel_pytree(vg(theta, train)[1])[0]))
    G = np.stack(gs)
    mean = G.mean(axis=0)
    cos = [float(G[i] @ G[j] / np.linalg.norm(G[i]) / np.linalg.norm(G[j]))
           for i in range(draws) for j in range(i + 1, draws)]
    return dict(rel_spread=float(np.linalg.norm(G - mean, axis=1).mean() / np.linalg.norm(mean)),
                min_cosine=min(cos), norms=np.linalg.norm(G, axis=1).tolist())
