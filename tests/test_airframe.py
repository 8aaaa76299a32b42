"""Airframe files: the example loads and flies (experiments and sweep command lines, scenario 3
with the uncertainty spec), and every malformed file is one line naming the file and the field
(exit status 2 from the command lines, nothing written)."""

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
from test_experiments import _cli_in_process

from dobjax.params import Params
from experiments import scenario1, scenario3
from tuning import airframe, sweep

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "airframes" / "small_quad_1kg.yaml"


def test_the_example_is_a_1_kg_quad_with_015_m_arms():
    fields = airframe.load(EXAMPLE)
    assert fields["m"] == 1.0 and fields["la"] == 0.15
    p = airframe.apply(Params(), EXAMPLE)
    assert (p.m, p.la, p.thrust_max) == (1.0, 0.15, 6.0)
    np.testing.assert_array_equal(p.I, [4.2e-3, 4.2e-3, 8.0e-3])
    assert p.W6 == Params().W6 and p.t_fail == Params().t_fail  # the scenario keeps the rest
    prov = airframe.provenance(EXAMPLE)
    assert prov["thrust_to_weight"] == pytest.approx(4 * 6.0 / 9.81)
    assert prov["params"]["I"] == [4.2e-3, 4.2e-3, 8.0e-3] and len(prov["sha256"]) == 64


def test_mass_without_a_thrust_limit_keeps_thrust_to_weight_two(tmp_path):
    path = tmp_path / "heavy.yaml"
    path.write_text("m: 3.0\n")
    assert airframe.apply(Params(), path).thrust_max == pytest.approx(3.0 * 9.81 / 2)


BAD = {
    "unknown key": ("m: 1.0\nmass_kg: 1.0\n", "mass_kg"),
    "wrong shape": ("I: [4.2e-3, 4.2e-3]\n", "I"),
    "not a number": ("m: heavy\n", "m"),
    "a boolean": ("la: true\n", "la"),
    "non-finite": ("m: .nan\n", "m"),
    "infinite": ("Ab: [0.01, .inf, 0.02]\n", "Ab"),
    "zero": ("la: 0.0\n", "la"),
    "negative": ("b: -3.0e-5\n", "b"),
    "negative noise": ("noise_std: [0.02, -0.05, 0.005, 0.01]\n", "noise_std"),
    "cannot hover": ("m: 1.0\nthrust_max: 2.0\n", "thrust_max"),
    "not a mapping": ("- m: 1.0\n", "mapping"),
    "empty": ("", "mapping"),
    "bad name": ("name: [1, 2]\n", "name"),
    "not YAML": ("m: [1.0\n", "YAML"),
}


@pytest.mark.parametrize("case", list(BAD), ids=list(BAD))
def test_a_bad_file_is_one_line_naming_the_file_and_the_field(case, tmp_path):
    text, named = BAD[case]
    path = tmp_path / "frame.yaml"
    path.write_text(text)
    with pytest.raises(airframe.AirframeError) as excinfo:
        airframe.apply(Params(), path)
    msg = str(excinfo.value)
    assert "\n" not in msg and str(path) in msg and named in msg, msg


@pytest.mark.parametrize("main, argv", [
    (scenario1.main, []), (scenario3.main, []), (scenario3.main, ["--grid"]),
    (sweep.main, ["--scenario", "scenario3", "--seeds", "4"]),
], ids=["experiments.scenario1", "experiments.scenario3", "scenario3 --grid", "sweep"])
def test_the_command_lines_exit_2_on_a_bad_airframe_and_write_nothing(main, argv, tmp_path,
                                                                       capsys):
    path = tmp_path / "frame.yaml"
    path.write_text("m: 1.0\nI: [1e-3, 1e-3]\n")
    out = tmp_path / "out"
    status, err = _cli_in_process(main, argv + ["--out", str(out), "--airframe", str(path)],
                                  capsys)
    assert status == 2 and len(err) == 1 and str(path) in err[0] and "'I'" in err[0], err
    assert not out.exists()


def test_the_example_flies_scenario1_from_the_experiments_command_line(tmp_path):
    out = tmp_path / "s1"
    assert scenario1.main(["--out", str(out), "--horizon", "2", "--airframe", str(EXAMPLE)]) == 0
    doc = json.loads((out / "metrics.json").read_text())
    assert doc["airframe"]["file"] == str(EXAMPLE) and doc["airframe"]["params"]["m"] == 1.0
    for run in doc["runs"].values():
        assert run["diverged"] is False
        # hover thrust of the 1 kg airframe, not the paper's 22 N: U1 stays near m g
        assert 0.9 * 9.81 < run["max_abs_input"]["U1_N"] < 1.5 * 9.81


def test_the_example_flies_a_scenario3_sweep_with_its_own_spread(tmp_path):
    """Scenario 3 through the sweep's command line: the default spec's thrust_max (10 %) and
    noise scale act, relative to the airframe's limit (6 N, not the paper's 11 N)."""
    out = tmp_path / "sweep"
    argv = ["--scenario", "scenario3", "--airframe", str(EXAMPLE), "--seeds", "4", "--batch", "4",
            "--horizon", "1", "--settle", "0.5", "--quiet", "--no-figures", "--out", str(out)]
    assert sweep.main(argv) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["airframe"]["params"]["thrust_max"] == 6.0
    assert {"thrust_max", "noise_scale", "lag_pole"} <= set(summary["uncertainty"])
    with open(out / "flights.csv") as fh:
        rows = list(csv.DictReader(fh))
    limits = np.array([float(r["thrust_max"]) for r in rows])
    assert np.all((limits >= 0.9 * 6.0) & (limits <= 1.1 * 6.0))
    scales = np.array([float(r["noise_scale"]) for r in rows])
    assert np.all((scales >= 0.5) & (scales <= 2.0)) and len(set(scales)) == 4
    assert not any(r["diverged"] == "true" for r in rows)
    assert all(math.isfinite(float(r["rms_pos_m"])) for r in rows)
