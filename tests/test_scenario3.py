"""Scenario 3 (field conditions): its definition, a 40 s flight of the paper's gains, and
derivatives through the smooth thrust limit, the zero-order hold and the sensor noise against
central finite differences (x64, short flight)."""

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from dobjax import fold, scenarios, simulate
from dobjax.params import Params, paper_gains


def test_scenario3_is_scenario1_in_field_conditions():
    cfg, params, gains = scenarios.scenario3()
    s1 = scenarios.scenario1()[0]
    assert dataclasses.replace(cfg, rotor_lag=False, actuator_limits=False, sensor_noise=False,
                               control_rate=0.0, control_delay=0) == s1
    assert (cfg.rotor_lag, cfg.actuator_limits, cfg.sensor_noise) == (True, True, True)
    assert (cfg.control_rate, cfg.control_delay, cfg.control_every) == (250.0, 1, 4)
    assert params.lag_pole == 20.0 and 4 * params.thrust_max == pytest.approx(2 * 2.25 * 9.81)
    for a, b in zip(params, Params(), strict=True):
        np.testing.assert_array_equal(a, b)
    for a, b in zip(gains, paper_gains(), strict=True):
        np.testing.assert_array_equal(a, b)
    c, p, _ = scenarios.get("scenario3", disc="tanh", thrust_max=8.0)
    assert c.disc == "tanh" and p.thrust_max == 8.0 and c.control_rate == 250.0


def test_paper_gains_fly_scenario3_through_the_failure():
    """40 s: past the gusts (10–25 s) and the failure (30 s); the front rotor is then commanded
    beyond its limit, which it cannot give."""
    cfg, params, gains = scenarios.scenario3(horizon=40.0)
    traj = jax.tree.map(np.asarray, simulate(cfg, params, gains, jax.random.PRNGKey(0)))
    assert not traj.diverged
    late = traj.t >= 35.0
    e = traj.X[late][:, [0, 1, 8]] - np.r_[params.x1d, params.x5d[0]]
    assert np.sqrt(np.mean(np.sum(e**2, axis=1))) < 0.1  # [m]
    assert np.any(traj.rotor_cmd[traj.t >= 30.0, 0] > params.thrust_max)
    assert np.abs(traj.X_measured - traj.X).max() > 0


@pytest.mark.slow
def test_derivatives_through_limit_hold_and_noise_match_central_differences():
    """A 0.3 s scenario-3 flight with the smooth law (tanh) and thrust_max just above hover, so
    the smooth limit is active at most samples; forward-mode derivatives (jvp) of a tracking
    loss along five directions — the gains, the actuator lead alone (each channel's), eq (56)'s
    cross weight alone, thrust_max, noise_std — against central differences. Each direction is
    checked on its own: each path must carry a derivative."""
    cfg, params, gains = scenarios.scenario3(disc="tanh", horizon=0.3, log_every=4,
                                             thrust_max=5.8,
                                             lead=np.array([1.3, 1.2, 1.4, 1.1]))
    key = jax.random.PRNGKey(3)
    names = ("k", "l", "Ld", "eps", "lead", "cross")

    def loss(theta):
        p = params._replace(thrust_max=theta["thrust_max"], noise_std=theta["noise_std"])

        def update(acc, smp):
            e = smp["X"][jnp.array([0, 1, 8])] - jnp.concatenate([p.x1d, p.x5d[:1]])
            cost = e @ e + smp["X"][4:6] @ smp["X"][4:6] + 1e-3 * smp["U"] @ smp["U"]
            saturated = jnp.any(smp["rotor_cmd"] > p.thrust_max)
            return (acc[0] + cost, acc[1] + saturated), ()

        (value, n_sat), _, _ = fold(cfg, p, gains._replace(**{n: theta[n] for n in names}), key,
                                    update, (jnp.zeros(()), jnp.zeros(())))
        return value, n_sat / cfg.n_log

    theta = {n: jnp.asarray(getattr(gains, n), dtype=float) for n in names}
    theta |= {"thrust_max": jnp.asarray(params.thrust_max), "noise_std": params.noise_std}
    rng = np.random.default_rng(0)
    zero = jax.tree.map(jnp.zeros_like, theta)
    directions = {
        "gains": zero | {n: jnp.asarray(rng.normal(size=np.shape(theta[n]))) for n in names},
        "lead": zero | {"lead": jnp.array([1.0, -0.5, 0.7, 0.3])},
        "cross": zero | {"cross": jnp.asarray(1.0)},
        "thrust_max": zero | {"thrust_max": jnp.asarray(1.0)},
        "noise_std": zero | {"noise_std": jnp.asarray(rng.normal(size=4) * 0.01)},
    }
    # one compiled function: the jvp also returns the loss, for the differences
    jvp = jax.jit(lambda th, v: jax.jvp(loss, (th,), (v,)))
    (value, saturated), _ = jvp(theta, zero)
    assert float(saturated) > 0.5  # the smooth limit is where the flight lives
    h = 1e-5
    for name, v in directions.items():
        exact = float(jvp(theta, v)[1][0])
        up, down = (float(jvp(jax.tree.map(lambda a, b, s=s: a + s * h * b, theta, v),
                              zero)[0][0]) for s in (1, -1))
        fd = (up - down) / (2 * h)
        assert abs(exact) > 1e-4 * float(value), (name, exact)  # this path carries a derivative
        assert exact == pytest.approx(fd, rel=1e-6), (name, exact, fd)


@pytest.mark.slow
def test_the_experiment_writes_its_figures_metrics_and_a_grid(tmp_path):
    """experiments/scenario3.py end to end: the flights (2 s) and a 1 × 2 × 1 grid of 4 flights
    per cell, then a --resume that flies nothing."""
    import json

    from experiments import scenario3

    out = tmp_path / "s3"
    assert scenario3.main(["--out", str(out), "--horizon", "2"]) == 0
    for name in ("s3_position_errors.png", "s3_attitude.png", "s3_rotors.png",
                 "s3_measured.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    runs = json.loads((out / "metrics.json").read_text())["runs"]
    assert set(runs) == {"scenario1", "scenario3"} and not runs["scenario3"]["diverged"]
    assert runs["scenario1"]["measured_minus_true_rms"]["position_m"] == 0.0
    assert 0.015 < runs["scenario3"]["measured_minus_true_rms"]["position_m"] < 0.03  # 2 cm
    grid = ["--grid", "--out", str(out), "--seeds", "4", "--grid-horizon", "1", "--rates", "250",
            "--noise", "0", "1", "--twr", "2"]
    assert scenario3.main(grid) == 0
    cells = json.loads((out / "grid.json").read_text())["cells"]
    assert sorted(cells) == ["rate=250Hz,noise=x0,twr=2", "rate=250Hz,noise=x1,twr=2"]
    assert all(c["flights"] == 4 and c["divergence_rate"] == 0 for c in cells.values())
    assert "| 250 Hz | 0 % · " in (out / "grid.md").read_text()
    assert (out / "grid_heatmap.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert scenario3.main(grid + ["--resume"]) == 0
    assert json.loads((out / "grid.json").read_text())["cells"] == cells  # nothing re-flown
