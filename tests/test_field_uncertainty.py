"""The uncertainty spec's field-condition entries: thrust_max, the sensor-noise scale, and the
static control rate and delay it refuses."""

import jax
import numpy as np
import pytest

from dobjax import scenarios
from dobjax.params import Params
from tuning import uncertainty

P = Params()


def spec_of(text: dict, scenario: str = "scenario3"):
    entries = uncertainty.parse_mapping(text, "test")
    return uncertainty.active(entries, scenarios.get(scenario)[0])


def draws(spec, n=2000):
    keys = jax.random.split(jax.random.PRNGKey(0), n)
    return jax.vmap(lambda k: uncertainty.sample(spec, k, P))(keys)


def test_noise_scale_multiplies_every_noise_channel_by_one_factor():
    spec, _ = spec_of({"noise_scale": {"uniform": [0.5, 2.0]}})
    d = draws(spec)
    s = np.asarray(d["noise_scale"])
    assert s.shape == (2000,) and 0.5 <= s.min() < 0.55 and 1.95 < s.max() <= 2.0
    assert abs(s.mean() - 1.25) < 4 * (1.5 / np.sqrt(12)) / np.sqrt(len(s))
    plants = jax.vmap(lambda x: uncertainty.perturb(P, {"noise_scale": x}))(d["noise_scale"])
    np.testing.assert_allclose(np.asarray(plants.noise_std), s[:, None] * P.noise_std,
                               rtol=1e-15)
    np.testing.assert_array_equal(np.asarray(plants.m), P.m)  # nothing else moves


def test_thrust_max_is_relative_to_the_nominal_limit():
    spec, _ = spec_of({"thrust_max": {"uniform": "10%"}})
    t = np.asarray(draws(spec)["thrust_max"])
    assert 0.9 * P.thrust_max <= t.min() < 0.91 * P.thrust_max
    assert 1.09 * P.thrust_max < t.max() <= 1.1 * P.thrust_max
    assert uncertainty.perturb(P, {"thrust_max": 7.5}).thrust_max == 7.5


def test_new_entries_act_only_where_their_switch_is_on():
    text = {"m": {"uniform": "10%"}, "thrust_max": {"uniform": "10%"},
            "noise_scale": {"uniform": [0.5, 2.0]}}
    for scenario in ("scenario1", "scenario2"):
        spec, inactive = spec_of(text, scenario)
        assert [n for n, _ in spec] == ["m"] and inactive == ["thrust_max", "noise_scale"]
    spec, inactive = spec_of(text, "scenario3")
    assert [n for n, _ in spec] == ["m", "thrust_max", "noise_scale"] and inactive == []


def test_adding_them_leaves_the_other_draws_alone():
    alone, _ = spec_of({"m": {"uniform": "10%"}})
    both, _ = spec_of({"m": {"uniform": "10%"}, "noise_scale": {"uniform": [0.5, 2.0]},
                       "thrust_max": {"normal": "5%"}})
    np.testing.assert_array_equal(np.asarray(draws(alone, 50)["m"]),
                                  np.asarray(draws(both, 50)["m"]))


@pytest.mark.parametrize("text, named", [
    ({"control_delay": {"uniform": [0, 2]}}, "control_delay"),
    ({"control_rate": {"uniform": [100, 500]}}, "control_rate"),
    ({"noise_scale": {"uniform": [-0.5, 2.0]}}, "noise_scale"),
    ({"thrust_max": {"normal": [11.0, 4.0]}}, "thrust_max"),  # support reaches below 0
])
def test_bad_entries_are_one_line_naming_the_field(text, named):
    with pytest.raises(uncertainty.SpecError) as excinfo:
        uncertainty.parse_mapping(text, "spec.yaml")
    msg = str(excinfo.value)
    assert "\n" not in msg and named in msg and "spec.yaml" in msg


def test_the_default_spec_varies_both_in_scenario3():
    entries = uncertainty.load_spec(uncertainty.DEFAULT_SPEC)
    spec, _ = uncertainty.active(entries, scenarios.scenario3()[0])
    described = uncertainty.spec_dict(spec)
    assert described["thrust_max"] == "uniform:10%"
    assert described["noise_scale"] == "uniform:0.5,2"
