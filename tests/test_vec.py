"""dobjax.vec against the jax.numpy expressions it replaces: values, under vmap, and gradients."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import vec

RNG = np.random.default_rng(0)


def test_stack_and_array_match_jax_numpy_and_keep_the_batch_axis_first():
    a, b, c = (jnp.asarray(RNG.normal(size=5)) for _ in range(3))
    assert np.array_equal(vec.stack([a, b, c]), jnp.stack([a, b, c]))
    assert np.array_equal(vec.array([[a[0], 1.0], [b[1], c[2]]]),
                          jnp.array([[a[0], 1.0], [b[1], c[2]]]))
    # under vmap the result is (batch, 3) either way; the jaxpr shows the layout difference
    batched = jax.vmap(lambda x: vec.stack([x[0], x[1] * 2, x[2]]))(jnp.ones((4, 3)))
    assert batched.shape == (4, 3) and np.array_equal(batched[:, 1], 2 * np.ones(4))
    jaxpr = jax.make_jaxpr(jax.vmap(lambda x: vec.stack([x[0], x[1]]) / 2))(jnp.ones((4, 3)))
    assert "transpose" not in str(jaxpr)


@pytest.mark.parametrize("rows", [[2, 3, 10], [4, 5, 9], [2, 3, 6, 7, 10, 11], [11, 0],
                                  [0, 1, 8, 2, 3, 10, 4, 5, 9, 6, 7, 11]])
def test_place_matches_an_index_array(rows):
    x = jnp.asarray(RNG.normal(size=len(rows)))
    want = np.zeros(12)
    want[rows] = x
    assert np.array_equal(vec.place(x, rows, 12), want)
    # place's adjoint picks: d/dx Σ w·place(x) = w[rows]
    w = jnp.asarray(RNG.normal(size=12))
    grad = jax.grad(lambda x_: jnp.sum(w * vec.place(x_, rows, 12)))(x)
    assert np.array_equal(grad, w[np.array(rows)])


def test_products_match_matmul_values_and_gradients():
    A, B = jnp.asarray(RNG.normal(size=(2, 3))), jnp.asarray(RNG.normal(size=(3, 2)))
    x, y = jnp.asarray(RNG.normal(size=3)), jnp.asarray(RNG.normal(size=2))
    np.testing.assert_allclose(vec.mv(A, x), A @ x, rtol=1e-14)
    np.testing.assert_allclose(vec.mtv(A, y), A.T @ y, rtol=1e-14)
    np.testing.assert_allclose(vec.mm(A, B), A @ B, rtol=1e-14)
    f = lambda A_: jnp.sum(jnp.sin(vec.mm(A_, B))) * jnp.sum(jnp.cos(vec.mtv(A_, y)))  # noqa: E731
    g = lambda A_: jnp.sum(jnp.sin(A_ @ B)) * jnp.sum(jnp.cos(A_.T @ y))  # noqa: E731
    np.testing.assert_allclose(jax.grad(f)(A), jax.grad(g)(A), rtol=1e-12)
    batched = jax.vmap(vec.mv)(jnp.stack([A, 2 * A]), jnp.stack([x, x]))
    np.testing.assert_allclose(batched, np.stack([A @ x, 2 * A @ x]), rtol=1e-14)


@pytest.mark.parametrize("axis", [0, 1, -1])
def test_unstack_matches_indexing_and_its_adjoint_is_one_concatenation(axis):
    A = jnp.asarray(RNG.normal(size=(3, 4)))
    parts = vec.unstack(A, axis)
    assert len(parts) == A.shape[axis]
    for i, p in enumerate(parts):
        assert np.array_equal(p, np.take(np.asarray(A), i, axis=axis))
    w = [RNG.normal(size=p.shape) for p in parts]

    def f(A_):
        return sum(jnp.sum(jnp.sin(p) * wi) for p, wi in zip(vec.unstack(A_, axis), w))

    def by_index(A_):
        return sum(jnp.sum(jnp.sin(jnp.take(A_, i, axis=axis)) * wi) for i, wi in enumerate(w))

    np.testing.assert_allclose(jax.grad(f)(A), jax.grad(by_index)(A), rtol=1e-14)
    eqns = [e.primitive.name for e in jax.make_jaxpr(jax.grad(f))(A).jaxpr.eqns]
    assert "pad" not in eqns and eqns.count("concatenate") == 1
    batched = jax.vmap(lambda a: vec.unstack(a, axis))(jnp.stack([A, 2 * A]))
    assert all(np.array_equal(b[1], 2 * p) for b, p in zip(batched, parts))


def _count(op: str, fn, *args) -> int:
    """How many times the optimised (XLA:CPU) program of fn computes `op`."""
    return jax.jit(fn).lower(*args).compile().as_text().count(f" {op}(")


def test_once_returns_its_values_and_xla_computes_each_once():
    x = jnp.asarray(RNG.normal(size=(64, 2)))

    def reads(x, share):
        s, c = jnp.sin(x[:, 0]), jnp.cos(x[:, 1])
        s, c = vec.once([s, c]) if share else (s, c)
        # reads that XLA fuses apart: each reduction is a fusion of its own
        return [jnp.sum(s * c), jnp.max(s / c), jnp.min(s + c), jnp.prod(s - 2.0 * c)]

    shared, plain = (jax.jit(lambda x, share=share: reads(x, share))(x) for share in (True, False))
    for got, want in zip(shared, plain):
        assert np.array_equal(got, want)
    assert _count("sine", lambda x: reads(x, True), x) == 1
    assert _count("sine", lambda x: reads(x, False), x) > 1  # what `once` is for

    def loss(x, share):
        return sum(jnp.sum(r) for r in reads(x, share))

    np.testing.assert_array_equal(jax.grad(loss)(x, True), jax.grad(loss)(x, False))
