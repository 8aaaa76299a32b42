"""experiments/: metric functions against hand-made signals; both scripts end to end (2 s)."""

from __future__ import annotations

import csv
import json
import math
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import yaml

from dobjax import paper_gains
from dobjax.params import Gains
from experiments import metrics, scenario1, scenario2
from tuning.gains_io import save_gains
from tuning.io import cli_errors

ROOT = Path(__file__).resolve().parents[1]
HORIZON = "2"

# --- metrics: independent truths ------------------------------------------------------------------


def test_total_variation_of_a_square_wave_is_4_A_f():
    A, f, dt, T = 0.7, 2.0, 1e-3, 10.0
    t = np.arange(0.0, T + dt / 2, dt)
    u = A * np.sign(np.sin(2 * np.pi * f * t + 0.1))  # phase: no sample sits on a jump
    tv = metrics.total_variation_rate(t, np.column_stack([u, -2 * u]))
    np.testing.assert_allclose(tv, [4 * A * f, 8 * A * f], rtol=1e-12)


def test_total_variation_of_a_ramp_is_its_slope():
    t = np.linspace(0.0, 3.0, 301)
    np.testing.assert_allclose(metrics.total_variation_rate(t, -2.5 * t), 2.5, rtol=1e-12)


def test_settling_time_of_an_exponential():
    tau, e0, band, dt = 0.8, 0.5, 0.05, 1e-3
    t = np.arange(0.0, 10.0, dt)
    ts = metrics.settling_time(t, -e0 * np.exp(-t / tau), band)
    assert abs(ts - tau * math.log(e0 / band)) <= dt


def test_settling_time_edge_cases():
    t = np.linspace(0.0, 1.0, 11)
    assert metrics.settling_time(t, np.full(11, 0.01), 0.05) == 0.0  # always inside
    assert metrics.settling_time(t, t, 0.5) is None  # leaves the band and ends outside
    e = np.zeros(11)
    e[3] = 1.0  # one excursion at t = 0.3: settled from the next sample
    assert metrics.settling_time(t, e, 0.5) == pytest.approx(0.4)


def test_max_abs_after():
    t = np.arange(5.0)
    y = np.array([[9.0, -9.0], [1.0, -3.0], [-2.0, 0.5], [0.0, 1.0], [1.5, 0.0]])
    np.testing.assert_array_equal(metrics.max_abs_after(t, y, 1.0), [2.0, 3.0])
    assert metrics.max_abs_after(t, y, 10.0) is None


def test_tracking_errors_sign_and_heading_wrap():
    X = np.zeros((1, 12))
    X[0, [0, 1, 8, 9]] = [0.2, -0.1, 10.0, math.radians(179.0)]
    e = metrics.tracking_errors(X, np.array([1.0, 1.0]), np.array([10.5, math.radians(-179.0)]))
    np.testing.assert_allclose(e[0], [0.8, 1.1, 0.5, math.radians(2.0)], atol=1e-12)


def test_frozen_flight_is_cut_where_it_froze():
    X = np.zeros((6, 12))
    X[:, 0] = [0.0, 1.0, 2.0, 3.0, 3.0, 3.0]
    assert metrics.frozen_from(X) == 3
    assert metrics.healthy_length(X, diverged=True) == 4
    assert metrics.healthy_length(X, diverged=False) == 6
    X[:, 0] = np.arange(6.0)
    assert metrics.frozen_from(X) == 5


def _flight(n=201, dt=0.01, diverged=False):
    """A hand-made hover: x, y, z, ψ at the set-point after t = 1 s, roll 10° at t = 0.5 s."""
    t = np.arange(n) * dt
    X = np.zeros((n, 12))
    X[:, [0, 1]] = 0.8 * np.minimum(t, 1.0)[:, None]
    X[:, 8] = 10.5
    X[:, 9] = math.radians(30.0)
    X[50, 4] = math.radians(10.0)
    X[:, 6] = 1e-9 * t  # a live flight never stands exactly still
    U = np.zeros((n, 4))
    U[:, 1] = np.where(np.arange(n) % 2, 0.5, -0.5)  # ±0.5 N m every sample: TV 1 N m per sample
    d = np.zeros((n, 6))
    d[:, 4] = -3.0
    dhat = d.copy()
    dhat[:, 4] = -3.0 + np.where(t < 1.0, 5.0, 0.25)  # large before the transient window only
    if diverged:
        X[120:] = X[119]
    return SimpleNamespace(t=t, X=X, U=U, d=d, dhat=dhat, diverged=np.bool_(diverged))


def test_flight_metrics_of_a_hand_made_flight():
    m = metrics.flight_metrics(_flight(), np.array([0.8, 0.8]), np.array([10.5, math.radians(30)]))
    assert m["diverged"] is False and m["diverged_at_s"] is None
    assert m["max_error"]["x_m"] == pytest.approx(0.8)
    assert m["final_error"] == {"x_m": 0.0, "y_m": 0.0, "z_m": 0.0, "psi_deg": 0.0}
    assert m["settling_time_s"]["x"] == pytest.approx(0.94)  # 0.8 (1 − t) ≤ 0.05 from t = 0.9375
    assert m["max_dob_error"]["dz_N"] == pytest.approx(0.25)
    assert m["max_tilt_deg"]["roll"] == pytest.approx(10.0)
    assert m["chattering_per_s"]["U2_Nm"] == pytest.approx(1.0 / 0.01)


def test_flight_metrics_stop_at_divergence():
    m = metrics.flight_metrics(_flight(diverged=True), np.array([0.8, 0.8]),
                               np.array([10.5, math.radians(30)]))
    assert m["diverged"] is True
    assert m["diverged_at_s"] == pytest.approx(1.19)
    assert m["max_error_late"] is None  # nothing after 10 s survives the cut


# --- the scripts, end to end ----------------------------------------------------------------------

S1_FILES = ["fig1_disturbances.png", "fig2_dob_error.png", "fig3_position_errors.png",
            "fig4_attitude.png", "fig5_controls.png", "fig6_errors_sgn.png",
            "fig7_controls_sgn.png", "metrics.json"]
S2_FILES = ["fig8_position_errors.png", "fig9_attitude.png", "fig10_controls.png", "metrics.json"]
RUN_KEYS = {"diverged", "diverged_at_s", "final_error", "max_error", "max_error_late",
            "settling_time_s", "max_dob_error", "max_tilt_deg", "max_abs_input",
            "chattering_per_s", "wall_time_s", "wall_time_cached_s"}


@pytest.fixture(scope="module")
def s1_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("s1")
    assert scenario1.main(["--out", str(out), "--horizon", HORIZON]) == 0
    return out


@pytest.fixture(scope="module")
def s2_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("s2")
    assert scenario2.main(["--out", str(out), "--horizon", HORIZON]) == 0
    return out


def _check_outputs(out: Path, files: list[str]) -> dict:
    assert sorted(p.name for p in out.iterdir()) == sorted(files)  # no temp files left behind
    for name in files[:-1]:
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    doc = json.loads((out / "metrics.json").read_text())
    assert doc["horizon_s"] == float(HORIZON) and doc["dtype"] == "float64"
    for run in doc["runs"].values():
        assert set(run) == RUN_KEYS
        assert run["wall_time_s"] > 0 and run["wall_time_cached_s"] > 0
    return doc


def test_scenario1_end_to_end(s1_out):
    doc = _check_outputs(s1_out, S1_FILES)
    assert set(doc["runs"]) == {"sat", "sgn"} and doc["gains"] == "paper"
    for run in doc["runs"].values():
        assert run["diverged"] is False
        # The errors start at set-point − initial state (Table 1): 0.8, 0.8, 0.5 m, 30°.
        for key, start in [("x_m", 0.8), ("y_m", 0.8), ("z_m", 0.5), ("psi_deg", 30.0)]:
            assert start * (1 - 1e-9) <= run["max_error"][key] < 1.1 * start
            assert abs(run["final_error"][key]) < start
        # U2 is unaffected by the front-rotor failure and there is none before 30 s (§4).
        assert run["max_dob_error"]["dp_Nm"] < 1e-9
        assert 0 < run["max_tilt_deg"]["roll"] < 45
    sat, sgn = doc["runs"]["sat"], doc["runs"]["sgn"]
    assert sgn["chattering_per_s"]["U1_N"] > 10 * sat["chattering_per_s"]["U1_N"]


def test_scenario2_end_to_end(s2_out):
    doc = _check_outputs(s2_out, S2_FILES)
    runs = doc["runs"]
    assert set(runs) == {"paper", "baseline", "baseline_Ld4"}
    assert not runs["paper"]["diverged"] and not runs["baseline"]["diverged"]
    assert runs["baseline_Ld4"]["diverged"] and 0 < runs["baseline_Ld4"]["diverged_at_s"] < 2
    for key in ("roll", "pitch"):  # the baseline overshoots more (Fig. 9)
        assert runs["baseline"]["max_tilt_deg"][key] > runs["paper"]["max_tilt_deg"][key]


def test_scenario1_with_a_gains_file_equals_table_4(s1_out, tmp_path):
    path = tmp_path / "paper.yaml"
    save_gains(path, paper_gains())
    out = tmp_path / "out"
    assert scenario1.main(["--out", str(out), "--horizon", HORIZON, "--gains", str(path)]) == 0
    doc, ref = (json.loads((d / "metrics.json").read_text()) for d in (out, s1_out))
    assert doc["gains"] == str(path)
    for name in ("sat", "sgn"):
        for d in (doc, ref):
            d["runs"][name].pop("wall_time_s"), d["runs"][name].pop("wall_time_cached_s")
        assert doc["runs"][name] == ref["runs"][name]


def _cli_in_process(main, argv, capsys) -> tuple[int, list[str]]:
    """What `sys.exit(cli_errors(main))` does, without a new interpreter: (status, stderr lines)."""
    capsys.readouterr()
    with pytest.raises(SystemExit) as exit_:
        cli_errors(lambda: main(argv))
    return exit_.value.code, capsys.readouterr().err.strip().splitlines()


def _bad_gains(tmp_path, case: str) -> Path:
    path = tmp_path / "gains.yaml"
    if case == "malformed":
        path.write_text("k: [1, 2\nl: ]\n")
    return path


@pytest.mark.parametrize("script", [scenario1, scenario2], ids=["scenario1", "scenario2"])
@pytest.mark.parametrize("case", ["missing", "malformed"])
def test_bad_gains_file_is_a_one_line_error(script, case, tmp_path, capsys):
    path, out = _bad_gains(tmp_path, case), tmp_path / "out"
    code, lines = _cli_in_process(script.main, ["--gains", str(path), "--out", str(out)], capsys)
    assert code == 2
    assert len(lines) == 1 and lines[0].startswith("error: ") and str(path) in lines[0]
    assert not out.exists()


def test_bad_horizon_is_a_one_line_error(tmp_path, capsys):
    argv = ["--horizon", "2.0005", "--out", str(tmp_path / "out")]
    code, lines = _cli_in_process(scenario1.main, argv, capsys)
    assert code == 2
    assert len(lines) == 1 and lines[0].startswith("error: ") and "horizon" in lines[0]


def test_the_command_line_exits_2_on_a_malformed_gains_file(tmp_path):
    path = _bad_gains(tmp_path, "malformed")
    proc = subprocess.run([sys.executable, "-m", "experiments.scenario1", "--gains", str(path),
                           "--out", str(tmp_path / "out")], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 2
    assert proc.stderr.strip().splitlines() == [f"error: {path}: not valid YAML at line 2"]


def test_sensitivity_variants_scale_one_gain_or_a_filter_frequency():
    """Scaling H3's ω_n by 2 keeps its damping: (ω², 2ζω) = (64, 16) → (256, 32); the xy chain
    H2–H4 scales three rows; `l4` (eq 65) is l[1]; every variant changes exactly one thing."""
    from experiments import sensitivity

    g = paper_gains()
    v = sensitivity.variants(g, 2.0)
    a0 = np.asarray(g.a)
    np.testing.assert_allclose(v["H3 w_n x2"].a[2], [256.0, 32.0])
    np.testing.assert_allclose(np.delete(v["H3 w_n x2"].a, 2, axis=0), np.delete(a0, 2, axis=0))
    np.testing.assert_allclose(v["H2-H4 w_n x2"].a[1:4], a0[1:4] * [4.0, 2.0])
    np.testing.assert_allclose(v["H2-H4 w_n x2"].a[[0, 4, 5]], a0[[0, 4, 5]])
    assert v["l4 x2"].l[1] == 2 * g.l[1] and v["eps x2"].eps == 2 * g.eps
    np.testing.assert_array_equal(v["lead3 x2"].lead, [1.0, 1.0, 2.0, 1.0])  # one channel each
    assert v["cross x2"].cross == 2.0
    assert not any(n.startswith("dlead") for n in v)  # the paper's law: no lead on d̂ to scale
    on = sensitivity.variants(g._replace(dlead=np.array([0.2, 0, 0, 0, 0.1, 0])), 2.0)
    assert {n for n in on if n.startswith("dlead")} == {"dlead1 x2", "dlead5 x2", "dlead_w x2",
                                                          "dlead_clip x2"}
    assert on["dlead5 x2"].dlead[4] == 0.2 and on["dlead_w x2"].dlead_w == 2 * g.dlead_w
    for name, changed in v.items():
        if changed is None or name == "as given":
            continue
        diff = [f for f in g._fields
                if not np.allclose(getattr(changed, f), getattr(g, f))]
        assert len(diff) == 1, (name, diff)


def test_tune_robust_presets_are_valid_tuner_commands(tmp_path):
    """Each preset of `experiments.tune_robust` parses as a tuner command line (flags exist, values
    pass `check_args`); the Adam run trains on scenarios 1–3 with the filters free and the sat law,
    the 16-variable one gates on scenario 3 without training on it."""
    from experiments import tune_robust
    from tuning import optimize

    args = {name: optimize.parse_args(flags + ["--out", str(tmp_path / "g.yaml")])
            for name, flags in tune_robust.PRESETS.items()}
    head = args["adam"]
    assert head.scenario == ["scenario1", "scenario2", "scenario3"] and head.law == "sat"
    assert head.tune_filters and head.saturation_margin == 0.5
    assert vars(args["field-tanh"]) == vars(head) | {"law": "tanh"}
    assert args["16var"].gate_scenario == ["scenario3"] and not args["16var"].tune_filters


def _gate_file(path):
    """A gains file (the paper's gains) with the provenance of a gate that flew 2 flights of 2 s
    of scenario 1 (sat law), as the tuner writes it; returns the scenario's (cfg, nominal, spec,
    settle)."""
    from tuning import gate, training, uncertainty

    entries = uncertainty.load_spec(uncertainty.DEFAULT_SPEC)
    scen = training.scenario_spec("scenario1", entries, 2.0, 1e-3, 1.0, law="sat")
    report = {"scenario1": gate.fly(*scen[:3], paper_gains(), paper_gains(), 2, 0, scen[3], 25.0)}
    save_gains(path, paper_gains(), dict(
        spec=str(uncertainty.DEFAULT_SPEC), vary=[], scenario=["scenario1"], horizon=2.0,
        dt=1e-3, settle=1.0, seed=0, validation=report))
    return scen


def test_tune_robust_draws_a_gate_runs_figures_without_a_history(tmp_path):
    """`--plots-only` on a folder that holds a gains file from the gate's one-step run and no
    history (the headline's folder): the gate's bars and the flight figures, no cost curve."""
    from experiments import tune_robust

    _gate_file(tmp_path / "tuned_gains.yaml")
    assert tune_robust.main(["--plots-only", "--out", str(tmp_path)]) == 0
    drawn = sorted(p.name for p in tmp_path.glob("*.png"))
    assert drawn == ["gate.png"] + [f"scenario1_flight0_{w}.png"
                                    for w in ("attitude", "controls", "position")]


def test_replay_flies_the_gates_validation_flight_again(tmp_path, capsys):
    """Flight 1 of a two-flight gate on scenario 1, drawn again from the gains file's provenance:
    its largest tilt is the sweep driver's figure of that flight (`montecarlo.run`, the gate's
    path), and `main` prints both gain sets per horizon and draws the longest one's figures."""
    from experiments import replay, tune_robust
    from tuning import montecarlo

    path = tmp_path / "g.yaml"
    cfg, nominal, spec, settle = _gate_file(path)
    prov = yaml.safe_load(path.read_text())["provenance"]
    want = montecarlo.run(cfg, nominal, {"paper": paper_gains()}, spec, 2, seed=0,
                          settle=settle).metrics["paper"]["max_tilt_deg"][1]
    flown = tune_robust.fly_both(*tune_robust.validation_flight(prov, "scenario1", 1),
                                 paper_gains(), paper_gains())
    assert replay.summary(flown["tuned"])["max_tilt_deg"] == pytest.approx(want, rel=1e-9)
    assert replay.main([str(path), "--scenario", "scenario1", "--flight", "1", "--horizon", "1",
                        "2", "--out", str(tmp_path / "fig")]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [x.split(":")[0] for x in lines] == [f"scenario1 flight 1 ({h} s), {w}"
                                                for h in (1, 2) for w in ("paper", "tuned")]
    assert sorted(p.name for p in (tmp_path / "fig").iterdir()) == [
        f"scenario1_flight1_{w}.png" for w in ("attitude", "controls", "position")]


def test_replay_flies_a_sweeps_flight_again_with_the_gains_it_recorded(tmp_path, capsys):
    """Flight 2 of a three-flight sweep of scenario 1 (1 s, base seed 3, the paper's gains
    against k × 1.5), drawn again from the sweep's record alone: each gain set's largest tilt is
    the sweep's own figure of that flight (flights.csv, `montecarlo.run` vmapped and sharded
    against one `simulate` here), and a flight the sweep did not fly is refused."""
    from experiments import replay, tune_robust
    from tuning import sweep

    g = paper_gains()
    save_gains(tmp_path / "k.yaml", g._replace(k=1.5 * np.asarray(g.k)))
    out = tmp_path / "sweep"
    assert sweep.main(["--gains", "paper", "--compare", str(tmp_path / "k.yaml"), "--scenario",
                       "scenario1", "--seeds", "3", "--seed", "3", "--horizon", "1", "--settle",
                       "0.5", "--no-figures", "--quiet", "--out", str(out)]) == 0
    rows = [r for r in csv.DictReader((out / "flights.csv").open()) if r["flight"] == "2"]
    want = {r["gains"]: float(r["max_tilt_deg"]) for r in rows}
    assert sorted(want) == ["k", "paper"] and want["k"] != pytest.approx(want["paper"], rel=1e-3)
    cfg, nominal, plant, key, gains = replay.sweep_flight(out, 2)
    assert cfg.horizon == 1.0 and float(plant.m) != float(nominal.m)  # the sweep's draw
    for who, traj in tune_robust.fly(cfg, nominal, plant, key, gains).items():
        assert replay.summary(traj)["max_tilt_deg"] == pytest.approx(want[who], rel=1e-9), who
    assert replay.main(["--sweep", str(out), "--flight", "2", "--horizon", "1.5"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [x.split(":")[0] for x in lines] == [f"scenario1 flight 2 (1.5 s), {w}"
                                                for w in ("paper", "k")]
    with pytest.raises(ValueError, match="the sweep flew flights 0 to 2"):
        replay.sweep_flight(out, 3)


def test_divergence_causes_authority_is_the_failed_rotors_share_of_the_hover_thrust():
    """The hover wrench U = (m g, 0, 0, 0) puts m g / 4 on each rotor of the simulator's mixer, so
    ρ = λ T_max / (m g / 4) is 1 exactly where the failed rotor at its limit carries its share;
    `binned` counts each flight once, the last bin closed."""
    import jax.numpy as jnp

    from dobjax import faults
    from dobjax.params import Params
    from experiments import divergence_causes as dc

    p = Params()
    np.testing.assert_allclose(faults.unmix(jnp.array([p.m * p.g, 0.0, 0.0, 0.0]), p),
                               np.full(4, p.m * p.g / 4), rtol=1e-6)
    draws = {"m": np.array([p.m, p.m]), "lam": np.array([0.5, 0.25]),
             "thrust_max": np.array([p.m * p.g / 2, p.m * p.g / 2])}
    np.testing.assert_allclose(dc.authority(draws, p.g), [1.0, 0.5])
    d = np.array([True, False, True, True, False])
    x = np.array([0.0, 0.5, 1.0, 2.0, 2.0])
    assert dc.binned(d, x, (0.0, 1.0, 2.0)) == [(1, 2), (2, 3)]
    assert dc.binned(d, x, (0.0, 1.0, np.inf)) == [(1, 2), (2, 3)]


def test_divergence_causes_splits_the_flights_with_room_by_lag_pole_and_noise():
    """Hand-counted: only flights with ρ ≥ room are counted, each in its (lag, noise) cell."""
    import types

    from dobjax.params import Params
    from experiments import divergence_causes as dc

    p = Params()
    hover = p.m * p.g / 4
    draws = {"m": np.full(5, p.m), "thrust_max": np.full(5, hover / 0.5),  # ρ = 2 λ
             "lam": np.array([0.7, 0.7, 0.7, 0.7, 0.4]),  # the last: ρ = 0.8, left out
             "lag_pole": np.array([12.0, 12.0, 25.0, 35.0, 12.0]),
             "noise_scale": np.array([1.7, 0.6, 1.7, 1.0, 1.7])}
    result = types.SimpleNamespace(draws=draws, metrics={
        "g": {"diverged": np.array([True, False, True, False, True])}})
    rows = dc.lag_table(result, 1.2).splitlines()[2:]
    assert rows == ["| g | [0, 15) | 0 / 1 (0%) | – | 1 / 1 (100%) |",
                    "| g | [15, 20) | – | – | – |",
                    "| g | [20, 30) | – | – | 1 / 1 (100%) |",
                    "| g | ≥ 30 | – | 0 / 1 (0%) | – |"]


def test_divergence_causes_counts_the_kept_flights_that_let_their_heading_go():
    """Hand-counted: of the flights kept, those past 10° of RMS heading error, in their ρ bin;
    a lost flight does not count, however far it turned."""
    import types

    from dobjax.params import Params
    from experiments import divergence_causes as dc

    p = Params()
    hover = p.m * p.g / 4
    draws = {"m": np.full(5, p.m), "thrust_max": np.full(5, hover / 0.5),  # ρ = 2 λ
             "lam": np.array([0.45, 0.45, 0.7, 0.7, 0.45])}  # ρ 0.9, 0.9, 1.4, 1.4, 0.9
    result = types.SimpleNamespace(draws=draws, metrics={"g": {
        "diverged": np.array([False, False, False, False, True]),
        "rms_psi_deg": np.array([40.0, 2.0, 11.0, 9.0, 90.0])}})
    rows = dc.spin_table(result, 10.0).splitlines()
    assert rows[2] == "| g | 1 / 2 | 0 / 0 | 0 / 0 | 0 / 0 | 1 / 2 |"


def test_divergence_causes_counts_two_sweeps_flight_by_flight():
    """Hand-counted cross-tab of the last gains set of each: held 0, let go 1, lost 2, flight by
    flight (a: 0 1 2 0, b: 0 0 2 2 → (held, held), (let go, held), (lost, lost), (held, lost));
    sweeps of other flights are refused."""
    import types

    from experiments import divergence_causes as dc

    draws = {"m": np.ones(4), "lam": np.full(4, 0.6), "thrust_max": np.full(4, 11.0)}

    def sweep(diverged, psi, d=draws):
        return types.SimpleNamespace(draws=d, metrics={
            "paper": {"diverged": np.zeros(4, bool), "rms_psi_deg": np.zeros(4)},
            "tuned": {"diverged": np.array(diverged), "rms_psi_deg": np.array(psi)}})

    a = sweep([False, False, True, False], [1.0, 30.0, 50.0, 2.0])
    b = sweep([False, False, True, True], [1.0, 3.0, 0.0, 0.0])
    rows = dc.against_table(a, b, 10.0).splitlines()[2:]
    assert [r.split(" | ")[1:] for r in rows] == [["1", "0", "1 |"], ["1", "0", "0 |"],
                                                  ["0", "0", "1 |"]]
    with pytest.raises(ValueError, match="same flights"):
        dc.against_table(a, sweep([False] * 4, [0.0] * 4, draws | {"m": np.full(4, 2.0)}), 10.0)


def test_divergence_causes_refuses_a_sweep_without_motor_limits(tmp_path):
    """A scenario-1 flights.csv has no thrust_max or noise column: one clear error, exit 2."""
    from tuning.flight_metrics import METRICS

    csv = tmp_path / "flights.csv"
    csv.write_text(",".join(["flight", "gains", "m", "lam", *METRICS, "diverged"]) + "\n"
                   + ",".join(["0", "paper", "2.2", "0.6", *["0.01"] * len(METRICS), "false"])
                   + "\n")
    proc = subprocess.run([sys.executable, "-m", "experiments.divergence_causes", "--flights",
                           str(csv), "--out", str(tmp_path / "out.md")], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.strip().splitlines() == [
        "error: flights.csv has no 'thrust_max' column: fly a scenario with motor limits, "
        "sensor noise and the failure (scenario3)"]
    assert not (tmp_path / "out.md").exists()


def test_sensitivity_scenario3_columns_pair_the_flights_neither_gain_set_lost():
    """By hand: the paper's gains lose flight 2, the variant flight 1, so scenario 3's late RMS
    and chattering ratios are taken on flight 0 alone (2/1 and 3/1); its divergences are 1."""
    from experiments import sensitivity
    from tuning.flight_metrics import CHATTER_COLS

    def metrics(rms, chatter, diverged):
        return {"rms_pos_m": np.array(rms), "rms_xy_m": np.array(rms),
                "diverged": np.array(diverged, bool)} | {c: np.array(chatter) for c in CHATTER_COLS}

    m = {"paper": metrics([1.0, 2.0, 3.0], [1.0, 1.0, 1.0], [0, 0, 1]),
         "v": metrics([2.0, 2.0, 9.0], [3.0, 1.0, 1.0], [0, 1, 0])}
    r = sensitivity.row("v", m, m, m)
    assert (r["s3_diverged"], r["s3_rms"], r["s3_chatter"]) == (1, 2.0, 3.0)


def test_sensitivity_chain_scales_the_h2_h4_filters_together_by_each_factor():
    from experiments import sensitivity

    g = paper_gains()
    v = sensitivity.chain(g, [1.5, 2.0])
    assert list(v) == ["paper", "as given", "H2-H4 w_n x1.5", "H2-H4 w_n x2"]
    a0 = np.asarray(g.a)
    np.testing.assert_allclose(v["H2-H4 w_n x1.5"].a[1:4], a0[1:4] * [2.25, 1.5])
    np.testing.assert_allclose(v["H2-H4 w_n x2"].a[[0, 4, 5]], a0[[0, 4, 5]])
    np.testing.assert_allclose(v["H2-H4 w_n x2"].k, g.k)


def test_sensitivity_only_refuses_an_unknown_variant_before_flying():
    from experiments import sensitivity

    with pytest.raises(ValueError, match="no variant 'Ld7 x2'"):
        sensitivity.main(["--factor", "2", "--only", "Ld5,Ld7", "--seeds", "1"])


def test_sensitivity_fly_hands_its_overrides_to_the_scenario(monkeypatch):
    """`fly(..., control_delay=0)` builds the scenario with that override; a misspelt one is
    refused by the scenario before anything flies."""
    from experiments import sensitivity

    seen = []
    monkeypatch.setattr(sensitivity.montecarlo, "run",
                        lambda cfg, *a, **k: seen.append(cfg) or SimpleNamespace(metrics={}))
    sensitivity.fly("scenario3", {"paper": None}, 1, 0.1, control_delay=0)
    sensitivity.fly("scenario3", {"paper": None}, 1, 0.1)
    assert [c.control_delay for c in seen] == [0, 1]
    with pytest.raises(ValueError, match="unknown scenario override 'delay'"):
        sensitivity.fly("scenario3", {"paper": None}, 1, 0.1, delay=0)


def test_sensitivity_fly_hands_vary_to_the_spec(monkeypatch):
    """`fly(..., vary=["lam=uniform:1,1"])` changes the default spec as the sweep's --vary does:
    the spec handed to the driver draws λ in [1, 1]; without it, the default's [0.5, 0.8]."""
    import jax

    from dobjax.params import Params
    from experiments import sensitivity
    from tuning import uncertainty

    specs = []
    monkeypatch.setattr(sensitivity.montecarlo, "run",
                        lambda cfg, nominal, sets, spec, *a, **k: specs.append(spec)
                        or SimpleNamespace(metrics={}))
    sensitivity.fly("scenario3", {"paper": None}, 1, 0.1, vary=["lam=uniform:1,1"])
    sensitivity.fly("scenario3", {"paper": None}, 1, 0.1)
    (with_vary, default) = (uncertainty.sample(sp, jax.random.key(0), Params())["lam"]
                            for sp in specs)
    assert float(with_vary) == 1.0
    assert 0.5 <= float(default) <= 0.8


# --- frontier: the gate's checks and issue 9's targets on hand-made flights ------------------------


def _flights(rms, tilt, chatter, sat, diverged, margin=1.0):
    from tuning.flight_metrics import CHATTER_COLS, MARGIN_COLS

    n = len(rms)
    return ({"rms_pos_m": np.array(rms, float), "max_tilt_deg": np.array(tilt, float),
             "sat_frac": np.array(sat, float), "diverged": np.array(diverged, bool),
             "rms_psi_deg": np.full(n, 0.5)}
            | {c: np.array(chatter, float) for c in CHATTER_COLS}
            | {c: np.full(n, margin) for c in MARGIN_COLS})


def test_frontier_grid_flies_every_chain_lead_and_cross_combination():
    """The factors scale the file's own lead and cross weight (1.2 × 1.5, 0.8 × 0.5), and factors
    of 1 fly the file's gains as they are."""
    from experiments import frontier

    g = paper_gains()._replace(lead=np.array([1.2, 1.2, 1.2, 2.0]), cross=0.8)
    sets = frontier.grid(g, [1.0, 2.0], [1.0, 1.5], [0.5])
    assert list(sets) == ["chain x1, L x1, c x0.5", "chain x1, L x1.5, c x0.5",
                          "chain x2, L x1, c x0.5", "chain x2, L x1.5, c x0.5"]
    a0, s = np.asarray(g.a), sets["chain x2, L x1.5, c x0.5"]
    np.testing.assert_allclose(s.a[1:4], a0[1:4] * [4.0, 2.0])  # ω_n × 2, same damping
    np.testing.assert_allclose(s.a[[0, 4, 5]], a0[[0, 4, 5]])
    np.testing.assert_allclose(s.lead, [1.8, 1.8, 1.8, 3.0])
    assert math.isclose(s.cross, 0.4)
    np.testing.assert_allclose(s.k, g.k)
    same = frontier.grid(g, [1.0], [1.0], [1.0])["chain x1, L x1, c x1"]
    for f in Gains._fields:
        np.testing.assert_array_equal(np.asarray(getattr(same, f)), np.asarray(getattr(g, f)))


def test_frontier_judges_each_set_by_the_gates_checks_and_the_issues_targets():
    """By hand, on four flights per scenario: the paper's gains against themselves pass every gate
    check and miss only the 0.5× tracking target (ratio 1); a set at 0.4× the error that chatters
    2.5× in scenario 2 fails that check alone; one that loses a scenario-3 flight the paper's
    gains keep fails divergence there, and its p95 tilt 1.5× the paper's misses the tilt target
    (which the issue sets on the sweeps of scenarios 1 and 3, not on scenario 2's set-point step)."""
    from dobjax import scenarios
    from experiments import frontier

    cfgs = {s: scenarios.get(s, horizon=2.0, disc="sat")[0] for s in frontier.SCENARIOS}
    rms, tilt, keep = [1.0, 2.0, 3.0, 4.0], [5.0, 6.0, 7.0, 8.0], [0, 0, 0, 0]
    paper = _flights(rms, tilt, [1.0] * 4, [0.01] * 4, keep)
    fast = _flights(0.4 * np.array(rms), tilt, [1.0] * 4, [0.01] * 4, keep)
    chatty = _flights(0.4 * np.array(rms), tilt, [2.5] * 4, [0.01] * 4, keep)
    lossy = _flights(0.4 * np.array(rms), 1.5 * np.array(tilt), [1.0] * 4, [0.01] * 4,
                     [0, 0, 0, 1])
    m = {s: {"paper": paper, "same": paper, "fast": fast, "lossy": fast} for s in cfgs}
    m["scenario2"]["fast"] = chatty
    m["scenario3"]["lossy"] = lossy
    m["scenario2"]["lossy"] = _flights(0.4 * np.array(rms), 1.5 * np.array(tilt), [1.0] * 4,
                                       [0.01] * 4, keep)  # tilt target: scenarios 1 and 3 only

    same = frontier.judge("same", m, cfgs)
    assert same["gate"] == []
    assert same["targets"] == ["scenario1 late RMS mean", "scenario1 late RMS p99"]
    assert same["scenarios"]["scenario1"]["rms_p99"] == 1.0

    fast_ = frontier.judge("fast", m, cfgs)
    assert fast_["gate"] == ["scenario2 chattering"] and fast_["targets"] == []
    s1 = fast_["scenarios"]["scenario1"]
    assert math.isclose(s1["rms_mean"], 0.4) and math.isclose(s1["rms_p99"], 0.4)
    np.testing.assert_allclose(fast_["scenarios"]["scenario2"]["chatter"], [2.5] * 3)
    assert frontier.table({"fast": fast_}).splitlines()[2].split(" | ")[3:5] == [
        "1.00 / 2.50 / 1.00", "1.00 / 1.00 / 1.00"]

    lossy_ = frontier.judge("lossy", m, cfgs)
    assert lossy_["gate"] == ["scenario3 divergence"]
    assert lossy_["targets"] == ["scenario3 tilt p95"]
    s3 = lossy_["scenarios"]["scenario3"]
    assert (s3["lost"], s3["paper_lost"]) == (1, 0)
    assert math.isclose(s3["tilt_p95"], 1.5)


def test_frontier_refuses_a_negative_cross_weight_before_flying(capsys):
    from experiments import frontier

    status, err = _cli_in_process(frontier.main, ["--cross", "1,-0.5", "--seeds", "1"], capsys)
    assert (status, err) == (2, ["error: --chain and --lead must be positive, --cross "
                                 "non-negative, all finite; --seeds at least 1"])


def test_tilt_check_judges_both_rules_by_hand():
    """Four flights, the last lost by the paper's gains (90°, left out). Paper 30° on one flight,
    tuned 26° on another: the largest rule passes (26 ≤ max(25, 30)), the count rule too (one
    flight each way). Paper below 25° everywhere, tuned 26° once: the largest rule fails, the count
    rule passes (p = 1/2). Power: a set past the limit on every one of 5 flights, the paper's on
    none, fails every time (p = 1/32); on 4 never (p = 1/16)."""
    from experiments import tilt_check

    keep = [0, 0, 0, 1]
    paper = _flights([1.0] * 4, [30.0, 10.0, 10.0, 90.0], [1.0] * 4, [0.0] * 4, keep)
    tuned = _flights([1.0] * 4, [10.0, 26.0, 10.0, 10.0], [1.0] * 4, [0.0] * 4, [0] * 4)
    assert tilt_check.verdicts(paper, tuned, 25.0) == (True, True, 3)
    calm = _flights([1.0] * 4, [10.0, 10.0, 10.0, 90.0], [1.0] * 4, [0.0] * 4, keep)
    assert tilt_check.verdicts(calm, tuned, 25.0) == (False, True, 3)
    rng = np.random.default_rng(0)
    assert tilt_check.power(5, 0.0, 1.0, 20, rng) == 1.0
    assert tilt_check.power(4, 0.0, 1.0, 20, rng) == 0.0


# --- target_search: CMA-ES on the issue's own criterion -------------------------------------------


def test_target_search_round_trips_every_searched_gain_through_its_log_vector():
    from experiments import target_search

    g = paper_gains()._replace(lead=np.array([1.5, 1.2, 1.2, 1.0]), cross=0.5)
    x = target_search.to_x(g)
    assert x.shape == (6 + 3 + 6 + 1 + 12 + 4 + 1,)
    back = target_search.to_gains(x, g)
    for f in target_search.FIELDS:
        np.testing.assert_allclose(np.asarray(getattr(back, f)), np.asarray(getattr(g, f)),
                                   rtol=1e-12)
    assert math.isclose(target_search.to_gains(x + np.log(2.0), g).eps, 2.0 * g.eps)


def test_target_search_scores_the_tracking_ratio_plus_each_shortfall_by_hand():
    """On four flights per scenario: a set at 0.4× the paper's error that passes everything scores
    0.4; one that also chatters 2.5× in scenario 2 (shortfall 2.5/2 − 1 = 0.25 in each of U2–U4),
    loses one scenario-3 flight more than the paper's (0.05) and saturates 0.07 where the paper's
    gains saturate 0.01 (allowed 0.03: (0.07 − 0.01 − 0.02) / 0.02 = 2) scores 0.4 + 10 · 2.8.
    With a budget of 3 lost flights in scenario 3 its lost flight is free; with 1 it is free as
    well, and with 0 it costs 0.05 again."""
    from dobjax import scenarios
    from experiments import frontier, target_search

    cfgs = {s: scenarios.get(s, horizon=2.0, disc="sat")[0] for s in frontier.SCENARIOS}
    rms, tilt, keep = [1.0, 2.0, 3.0, 4.0], [5.0, 6.0, 7.0, 8.0], [0, 0, 0, 0]
    paper = _flights(rms, tilt, [1.0] * 4, [0.01] * 4, keep)
    good = _flights(0.4 * np.array(rms), tilt, [1.0] * 4, [0.01] * 4, keep)
    m = {s: {"paper": paper, "good": good, "bad": good} for s in cfgs}
    m["scenario2"]["bad"] = _flights(0.4 * np.array(rms), tilt, [2.5] * 4, [0.01] * 4, keep)
    m["scenario3"]["bad"] = _flights(0.4 * np.array(rms), tilt, [1.0] * 4, [0.07] * 4,
                                     [0, 0, 0, 1])
    assert math.isclose(target_search.score(frontier.judge("good", m, cfgs)), 0.4)
    bad = frontier.judge("bad", m, cfgs)
    assert math.isclose(target_search.violation(bad), 3 * 0.25 + 0.05 + 2.0)
    assert math.isclose(target_search.score(bad), 0.4 + 10 * 2.8)
    for lost, cost in ((3, 0.0), (1, 0.0), (0, 0.05)):
        allowed = {"scenario2": 0, "scenario3": lost}
        assert math.isclose(target_search.violation(bad, allowed=allowed), 0.75 + cost + 2.0)
    m["scenario1"]["bad"] = _flights(rms, tilt, [1.0] * 4, [0.01] * 4, [1, 1, 1, 1])
    assert target_search.score(frontier.judge("bad", m, cfgs)) == target_search.WORST


def test_target_search_aimed_at_scenario3_scores_its_lost_fraction_under_the_ceiling():
    """Scenario 3 loses 30 flights where the paper's gains lose 120, scenario 1 flies at 0.40 /
    0.45× and every check passes: aimed at scenario 3 the score is 30 / 120 = 0.25 under the
    ceiling 0.5, and 0.25 + 10 × (0.45 − 0.40) = 0.75 under 0.40; aimed at scenario 1 it is 0.45.
    A set with no scenario-3 figures (every flight lost) scores WORST when aimed there."""
    from experiments import target_search

    f1 = dict(lost=0, paper_lost=0, rms_mean=0.40, rms_p99=0.45, chatter=[1.0] * 3,
              sat=(None, None), tilt_p95=1.0)
    f3 = dict(lost=30, paper_lost=120, rms_mean=0.8, rms_p99=0.8, chatter=[1.0] * 3,
              sat=(0.02, 0.02), tilt_p95=1.0)
    r = dict(scenarios={"scenario1": f1, "scenario3": f3}, gate=[], targets=[])
    assert target_search.violation(r) == 0.0
    assert math.isclose(target_search.score(r, aim="scenario3"), 0.25)
    assert math.isclose(target_search.score(r, aim="scenario3", ceiling=0.40), 0.75)
    assert math.isclose(target_search.score(r), 0.45)
    r["scenarios"].pop("scenario3")
    assert target_search.score(r, aim="scenario3") == target_search.WORST


def test_target_search_prices_the_light_flights_lost_beyond_their_budget_alone():
    """A result that passes every check and loses 5 light scenario-3 flights where the paper's
    gains lose 2: 3 × 0.05 beyond the paper's, 0.05 beyond a budget of 4, nothing beyond 6."""
    from experiments import target_search

    f = dict(lost=0, paper_lost=0, chatter=[1.0] * 3, sat=(None, None), tilt_p95=1.0)
    r = dict(scenarios={"scenario1": f}, gate=[], targets=[],
             light={"scenario3 light": dict(lost=5, paper_lost=2)})
    assert math.isclose(target_search.violation(r), 0.15)
    for budget, cost in ((4, 0.05), (6, 0.0)):
        allowed = {"scenario3 light": budget}
        assert math.isclose(target_search.violation(r, allowed=allowed), cost)


def test_target_search_light_airframes_are_15_to_25_percent_below_the_models_mass(monkeypatch):
    """The light runs fly the sweep's flights with the mass drawn in 1.6875–1.9125 kg (0.75 and
    0.85 × the model's 2.25 kg, results/sweep_wide/light/fly.sh), keyed "SCENARIO light", and
    their budget is the paper's lost flights there."""
    from experiments import target_search

    calls = []

    def fake_fly(name, sets, n, horizon, seed, vary=()):
        calls.append((name, n, seed, list(vary)))
        return {k: {"diverged": np.arange(n) < (2 if vary else 1)} for k in sets}

    monkeypatch.setattr(target_search, "fly", fake_fly)
    flights = target_search.Flights({"scenario3": 4}, 50.0, 1, light={"scenario3": 6})
    assert calls == [("scenario3", 4, 1, []), ("scenario3", 6, 1, ["m=uniform:1.6875,1.9125"])]
    assert flights.allowed == {"scenario3": 1, "scenario3 light": 2}


def test_target_search_allows_the_reference_losses_less_the_margin_never_below_none():
    from experiments import target_search

    ref = {"scenario1": {"diverged": np.array([False, True])},
           "scenario2": {"diverged": np.array([True, False, False])},
           "scenario3": {"diverged": np.array([True] * 86 + [False] * 298)}}
    assert target_search.allowance(ref, 0) == {"scenario2": 1, "scenario3": 86}
    assert target_search.allowance(ref, 3) == {"scenario2": 0, "scenario3": 83}


def test_target_search_refuses_the_sweeps_seed_before_flying(tmp_path, capsys):
    from experiments import target_search

    status, err = _cli_in_process(target_search.main, [
        "--search-seed", "0", "--seeds", "1,1,1", "--horizon", "12", "--generations", "0",
        "--out", str(tmp_path)], capsys)  # small: a broken check flies little
    assert status == 2 and err[0].startswith("error: --seeds takes three positive integers")


def test_target_search_resumes_only_the_run_its_state_holds(tmp_path, capsys):
    import pickle

    import cma

    from experiments import target_search

    es = cma.CMAEvolutionStrategy(target_search.to_x(paper_gains()), 0.1, {"verbose": -9})
    run = dict(gains="paper", seeds=[48, 16, 96], horizon=50.0, sigma0=0.1, popsize=6,
               search_seed=1)
    (tmp_path / "state.pkl").write_bytes(pickle.dumps((es, None, 0, run)))
    argv = ["--gains", "paper", "--seeds", "1,1,1", "--horizon", "12", "--generations", "0",
            "--resume", "--out", str(tmp_path)]  # small: a broken check flies little
    status, err = _cli_in_process(target_search.main, argv, capsys)
    assert status == 2 and len(err) == 1
    assert err[0].startswith(f"error: {tmp_path / 'state.pkl'} is a run of other flags")
    assert "'popsize': 6" in err[0]


# --- blend: a gain set between two others ---------------------------------------------------------


def test_blend_is_the_geometric_mean_halfway_and_each_end_at_0_and_1(tmp_path, capsys):
    """Written by its CLI: t = ½ gives √(g_A g_B) gain by gain (k1: √(2 · 8) = 4; ε: √(0.1 · 0.4)
    = 0.2; lead: √(4 · 1) = 2 and √(9 · 1) = 3, B leaving it out for the paper's 1), t = 0 gives
    A, t = 1 gives B."""
    from experiments import blend
    from tuning.gains_io import load_gains

    a = paper_gains()._replace(k=np.r_[2.0, paper_gains().k[1:]], eps=0.1,
                               lead=np.array([4.0, 4.0, 4.0, 9.0]))
    b = paper_gains()._replace(k=np.r_[8.0, paper_gains().k[1:]], eps=0.4)
    save_gains(tmp_path / "a.yaml", a)
    save_gains(tmp_path / "b.yaml", b)
    out = tmp_path / "half.yaml"
    argv = [str(tmp_path / "a.yaml"), str(tmp_path / "b.yaml"), "--t", "0.5", "--out", str(out)]
    assert blend.main(argv) == 0
    half = load_gains(out)
    assert math.isclose(half.k[0], 4.0, rel_tol=1e-12)
    assert math.isclose(half.eps, 0.2, rel_tol=1e-12)
    np.testing.assert_allclose(half.lead, [2.0, 2.0, 2.0, 3.0], rtol=1e-12)
    np.testing.assert_allclose(half.a, paper_gains().a, rtol=1e-12)
    for t, want in ((0.0, a), (1.0, b)):
        g = blend.blend(a, b, t)
        for f in Gains._fields:
            np.testing.assert_allclose(np.asarray(getattr(g, f)), np.asarray(getattr(want, f)),
                                       rtol=1e-12)
    status, err = _cli_in_process(blend.main, argv[:2] + ["--t", "1.5", "--out", str(out)], capsys)
    assert (status, err) == (2, ["error: --t must lie in [0, 1], got 1.5"])


def test_blend_set_pins_one_named_gain_after_blending_and_refuses_unknown_names(tmp_path, capsys):
    """`--set Ld6=4 --set l4=30 --set lead3=1.5` changes the sixth DOB gain (yaw), l[1] (eq 65's
    l4) and the pitch channel's actuator lead of the blend to exactly those values and nothing
    else; `--set dlead5=0` turns a τ off (a gain that may be 0) and `--chain 2` scales H2–H4 by
    (4, 2); an unknown name, a value < 0 or a 0 where the gain must be positive is one line, exit
    2, and no file."""
    from experiments import blend
    from tuning.gains_io import load_gains

    b = paper_gains()._replace(Ld=np.full(6, 9.0), eps=0.4)
    save_gains(tmp_path / "b.yaml", b)
    out = tmp_path / "set.yaml"
    assert blend.main(["paper", str(tmp_path / "b.yaml"), "--t", "0.5", "--set", "Ld6=4",
                       "--set", "l4=30", "--set", "dlead5=0.25", "--set", "lead3=1.5",
                       "--out", str(out)]) == 0
    got, want = load_gains(out), blend.blend(paper_gains(), b, 0.5)
    np.testing.assert_allclose(got.Ld, [6.0] * 5 + [4.0], rtol=1e-12)  # √(4 · 9) = 6
    np.testing.assert_allclose(got.l, [1.0, 30.0, 2.0], rtol=1e-12)
    np.testing.assert_array_equal(got.dlead, [0.0] * 4 + [0.25, 0.0])  # the lead on d̂, z only
    np.testing.assert_array_equal(got.lead, [1.0, 1.0, 1.5, 1.0])
    for f in set(Gains._fields) - {"Ld", "l", "dlead", "lead"}:
        np.testing.assert_array_equal(np.asarray(getattr(got, f)), np.asarray(getattr(want, f)))
    assert blend.main([str(out), str(out), "--t", "0", "--set", "dlead5=0", "--chain", "2",
                       "--out", str(tmp_path / "chain.yaml")]) == 0
    again = load_gains(tmp_path / "chain.yaml")
    np.testing.assert_array_equal(again.dlead, np.zeros(6))
    np.testing.assert_allclose(again.a[1:4], np.asarray(got.a)[1:4] * [4.0, 2.0], rtol=1e-12)
    np.testing.assert_allclose(again.a[[0, 4, 5]], np.asarray(got.a)[[0, 4, 5]], rtol=1e-12)
    assert blend.main(["paper", "paper", "--t", "0", "--set", "dob_sat2=1", "--set",
                       "dob_sat3=0.5", "--out", str(tmp_path / "dob.yaml")]) == 0
    np.testing.assert_array_equal(load_gains(tmp_path / "dob.yaml").dob_sat, [0, 1, 0.5, 0])
    assert blend.main([str(tmp_path / "dob.yaml"), "paper", "--t", "0.5", "--set", "yaw_yield=1",
                       "--out", str(tmp_path / "yaw.yaml")]) == 0
    yaw = load_gains(tmp_path / "yaw.yaml")  # A's dob_sat kept through the blend, the yield set
    assert yaw.yaw_yield == 1.0
    np.testing.assert_array_equal(yaw.dob_sat, [0, 1, 0.5, 0])
    for bad in ("Ld7=4", "Ld6=-1", "Ld6=x", "Ld6=0", "dlead5=-0.1", "dob_sat1=-1",
                "yaw_yield=-1"):
        status, err = _cli_in_process(
            blend.main, ["paper", "paper", "--t", "0", "--set", bad, "--out",
                         str(tmp_path / "no.yaml")], capsys)
        assert status == 2 and len(err) == 1 and repr(bad) in err[0], (bad, err)
    assert not (tmp_path / "no.yaml").exists()


def _two_set_flights(path, sets: dict) -> None:
    """A flights.csv of len(diverged) flights per gain set: every metric 1.0 but those given."""
    from tuning.flight_metrics import METRICS

    lines = [",".join(["flight", "gains", "m", *METRICS, "diverged"])]
    for label, cols in sets.items():
        for i, div in enumerate(cols["diverged"]):
            vals = [str(cols[c][i]) if c in cols else "1.0" for c in METRICS]
            lines.append(",".join([str(i), label, "2.0", *vals, str(div).lower()]))
    path.write_text("\n".join(lines) + "\n")


def test_sweep_table_row_by_hand(tmp_path):
    """Six flights: the paper's gains lose flight 5, the headline flights 4 and 5, so the ratios
    are taken on flights 0–3 (the lost flights' 1000s must not count). By hand: RMS mean
    1.5 / 2 = 0.75; p99 (linear) 1 + 0.97·2 = 2.94 against 2, 1.47; p95 tilt 5 + 0.85·20 = 22
    against 10; chattering 2, 0.5, 1. Bound conditions: the paper's kept flights 0–4 with flight
    4's l4 margin negative, 4 / 5; the headline's 0–3 with flight 0's l2 negative, 3 / 4."""
    from experiments import sweep_table

    big = 1000.0
    (tmp_path / "s").mkdir()
    _two_set_flights(tmp_path / "s" / "flights.csv", {
        "paper": {"diverged": [False] * 5 + [True], "rms_pos_m": [2, 2, 2, 2, 2, big],
                  "max_tilt_deg": [10, 10, 10, 10, 10, big], "chatter_U2": [1] * 5 + [big],
                  "chatter_U3": [2] * 5 + [big], "margin_l4": [1, 1, 1, 1, -1, -1]},
        "tuned_gains": {"diverged": [False] * 4 + [True, True], "rms_pos_m": [1, 1, 1, 3, big, big],
                        "max_tilt_deg": [5, 5, 5, 25, big, big], "chatter_U2": [2] * 4 + [big] * 2,
                        "chatter_U3": [1] * 4 + [big] * 2, "margin_l2": [-1, 1, 1, 1, -1, -1]}})
    text = sweep_table.table([("hand", str(tmp_path / "s"))])
    assert text.splitlines()[2] == ("| hand | 1 / 2 (1) | 0.750 / 1.470× | 2.20× "
                                    "| 2.00 / 0.50 / 1.00× | 80 / 75 % |")


def test_sweep_table_refuses_a_sweep_of_one_gain_set(tmp_path):
    """A sweep without --compare has nothing to compare: one line, exit 2, nothing written."""
    (tmp_path / "s").mkdir()
    _two_set_flights(tmp_path / "s" / "flights.csv", {"paper": {"diverged": [False, False]}})
    out = tmp_path / "table.md"
    proc = subprocess.run([sys.executable, "-m", "experiments.sweep_table", "--sweeps",
                           f"one={tmp_path / 's'}", "--out", str(out)], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.strip().splitlines() == [
        f"error: {tmp_path / 's'}/flights.csv: 1 gain sets, expected 2 (a sweep with --compare)"]
    assert not out.exists()


def test_sweep_table_a_set_that_loses_every_flight_has_no_ratios():
    """Nothing kept by both: the row still counts the losses, its figures are –."""
    from experiments import sweep_table

    m = {c: np.ones(2) for c in ("rms_pos_m", "max_tilt_deg", "chatter_U2", "chatter_U3",
                                 "chatter_U4", "margin_l2", "margin_l4", "margin_l6")}
    row = sweep_table.row(m | {"diverged": np.array([False, False])},
                          m | {"diverged": np.array([True, True])})
    assert sweep_table.line("x", row) == "| x | 0 / 2 (2) | – / –× | –× | – / – / –× | 100 / – % |"
