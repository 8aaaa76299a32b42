"""benchmarks/layout.py writes eqs (2–10) and (24–26) again on scalars; they must equal dobjax's."""

import numpy as np

from benchmarks import layout
from dobjax import model, scenarios


def test_scalar_plant_and_model_equal_dobjax_on_random_states():
    _, params, _ = scenarios.scenario1()
    rng = np.random.default_rng(3)
    for _ in range(5):  # float64 (conftest)
        X = rng.normal(size=12) * 0.5
        U, F = rng.normal(size=4) + [9.0, 0, 0, 0], rng.normal(size=3)
        plant = layout.plant_scalars(tuple(X), tuple(U), tuple(F), params)
        f = layout.f_scalars(tuple(X), tuple(U), params)
        np.testing.assert_allclose(np.stack(plant), model.plant(X, U, F, params), rtol=1e-12,
                                   atol=1e-12)
        np.testing.assert_allclose(np.stack(f), model.f(X, U, params), rtol=1e-12, atol=1e-12)


def test_layout_benchmark_runs_and_its_three_forms_agree(capsys):
    assert layout.main(["--batch", "4", "--steps", "20", "--rounds", "1"]) == 0
    assert "scalars, tuple state" in capsys.readouterr().out
