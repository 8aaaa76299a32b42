"""Gains YAML: exact round trip, and every malformed file → one-line error naming the field."""

import subprocess
import sys

import numpy as np
import pytest
import yaml

from dobjax import paper_gains
from tuning.gains_io import GainsError, load_gains, save_gains


def _odd_gains():
    g = paper_gains()
    return g._replace(k=np.array([1 / 3, 6.1, np.pi, 20.0, 1e-7, 2.0]), eps=0.1 + 0.2,
                      Ld=np.array([4.0, 4.5, 5.0, 1 / 7, 4.0, 4.0]),
                      lead=np.array([np.e / 2, 1.1, 1 / 3, 2.0]), cross=1 / 3,
                      dlead=np.array([0.1, 1 / 3, 0.0, 0.0, 0.2, 0.0]), dlead_w=7 * np.pi,
                      dlead_clip=1 / 7, dob_sat=np.array([0.0, 1 / 3, 1.0, np.pi]),
                      yaw_yield=2 / 3, rho_w=np.sqrt(2))


def test_round_trip_is_exact(tmp_path):
    g = _odd_gains()
    path = tmp_path / "g.yaml"
    save_gains(path, g, {"scenario": "scenario1", "seeds": [0, 8]})
    h = load_gains(path)
    for name in g._fields:
        np.testing.assert_array_equal(np.asarray(getattr(h, name)), np.asarray(getattr(g, name)))
    doc = yaml.safe_load(path.read_text())
    assert doc["provenance"]["scenario"] == "scenario1"
    assert {"date", "version"} <= set(doc["provenance"])


def test_save_is_atomic(tmp_path, monkeypatch):
    """A failure while writing leaves the old file intact and no temporary behind."""
    path = tmp_path / "g.yaml"
    save_gains(path, paper_gains())
    before = path.read_text()

    def boom(*a, **k):
        raise RuntimeError("disk full")

    monkeypatch.setattr(yaml, "safe_dump", lambda *a, **k: "k: [" + "1, " * 3)  # partial text
    import tuning.io

    monkeypatch.setattr(tuning.io.os, "replace", boom)
    with pytest.raises(RuntimeError):
        save_gains(path, _odd_gains())
    assert path.read_text() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g.yaml"]


def _good_doc():
    g = paper_gains()
    return {"k": g.k.tolist(), "l": g.l.tolist(), "Ld": g.Ld.tolist(), "a": g.a.tolist(),
            "eps": g.eps}


def _without(key):
    d = _good_doc()
    del d[key]
    return d


BAD = {
    "missing_key": (yaml.safe_dump(_without("Ld")), "Ld"),
    "wrong_shape": (yaml.safe_dump(_good_doc() | {"k": [1.0, 2.0, 3.0]}), "k"),
    "nan": (yaml.safe_dump(_good_doc()).replace("eps: 0.3", "eps: .nan"), "eps"),
    "negative_k": (yaml.safe_dump(_good_doc() | {"k": [1.0, -6.0, 15, 20, 1, 2]}), "k"),
    "unknown_key": (yaml.safe_dump(_good_doc() | {"kp": [1.0]}), "kp"),
    "not_yaml": ("k: [1, 2\nl: {", "YAML"),
    "not_a_mapping": ("- 1\n- 2\n", "mapping"),
    "not_numbers": (yaml.safe_dump(_good_doc() | {"l": ["a", "b", "c"]}), "l"),
    "zero_Ld": (yaml.safe_dump(_good_doc() | {"Ld": [4.0, 0.0, 4, 4, 4, 4]}), "Ld"),
    "zero_lead": (yaml.safe_dump(_good_doc() | {"lead": 0.0}), "lead"),
    "vector_lead": (yaml.safe_dump(_good_doc() | {"lead": [1.0, 2.0]}), "lead"),
    "negative_cross": (yaml.safe_dump(_good_doc() | {"cross": -0.5}), "cross"),
    "negative_dlead": (yaml.safe_dump(_good_doc() | {"dlead": [0.2, -0.1, 0, 0, 0, 0]}), "dlead"),
    "short_dlead": (yaml.safe_dump(_good_doc() | {"dlead": [0.2, 0.2]}), "dlead"),
    "negative_dob_sat": (yaml.safe_dump(_good_doc() | {"dob_sat": [0, -1.0, 0, 0]}), "dob_sat"),
    "negative_yaw_yield": (yaml.safe_dump(_good_doc() | {"yaw_yield": -0.5}), "yaw_yield"),
    "negative_rho_w": (yaml.safe_dump(_good_doc() | {"rho_w": -1.0}), "rho_w"),
    "zero_dlead_w": (yaml.safe_dump(_good_doc() | {"dlead_w": 0.0}), "dlead_w"),
    "zero_dlead_clip": (yaml.safe_dump(_good_doc() | {"dlead_clip": 0.0}), "dlead_clip"),
}


def test_file_without_lead_or_cross_flies_the_paper_law(tmp_path):
    """`lead`, `cross` and the d̂ lead are optional: a file written before they existed loads
    with lead and cross at 1 and the d̂ lead at τ = 0 (the paper's law); a cross weight of 0
    (no cross term) is allowed."""
    path = tmp_path / "old.yaml"
    path.write_text(yaml.safe_dump(_good_doc()))
    assert "lead" not in path.read_text() and "cross" not in path.read_text()
    g = load_gains(path)
    np.testing.assert_array_equal(g.lead, np.ones(4))
    assert g.cross == 1.0 and np.all(np.asarray(g.dlead) == 0.0)
    np.testing.assert_array_equal(g.dob_sat, np.zeros(4))
    assert g.yaw_yield == 0.0 and g.rho_w == 0.0
    path.write_text(yaml.safe_dump(_good_doc() | {"cross": 0.0}))
    assert load_gains(path).cross == 0.0


def test_one_lead_ratio_in_a_file_leads_all_four_channels(tmp_path):
    """A file from before the lead was per channel gives one ratio: every wrench channel gets it,
    and the file written back gives it four times."""
    path = tmp_path / "scalar_lead.yaml"
    path.write_text(yaml.safe_dump(_good_doc() | {"lead": 1.25, "dob_sat": 1.0}))
    g = load_gains(path)
    np.testing.assert_array_equal(g.lead, np.full(4, 1.25))
    np.testing.assert_array_equal(g.dob_sat, np.ones(4))  # one weight: all four channels too
    save_gains(tmp_path / "back.yaml", g)
    assert yaml.safe_load((tmp_path / "back.yaml").read_text())["lead"] == [1.25] * 4


@pytest.mark.parametrize("case", sorted(BAD))
def test_malformed_file_one_line_error(tmp_path, case):
    text, field = BAD[case]
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(GainsError) as err:
        load_gains(path)
    msg = str(err.value)
    assert "\n" not in msg and field in msg and str(path) in msg


@pytest.mark.parametrize("case", ["missing_key", "nan", "not_yaml"])
def test_malformed_file_cli_exit(tmp_path, case):
    """The optimizer CLI refuses a bad --init file with one stderr line and exit status 2."""
    text, field = BAD[case]
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    out = tmp_path / "never.yaml"
    r = subprocess.run([sys.executable, "-m", "tuning.optimize", "--init", str(path), "--out",
                        str(out), "--no-progress"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and field in lines[0]
    assert not out.exists()


def test_missing_file(tmp_path):
    with pytest.raises(GainsError, match="cannot read"):
        load_gains(tmp_path / "nope.yaml")
