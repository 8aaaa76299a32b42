"""The tuner's command line: resume, the validation gate, airframes, exit codes, and the
training/validation split against the sweep (short flights: 1.5 s, 2 training flights)."""

import dataclasses
import json
from pathlib import Path

import jax
import numpy as np
import pytest
import yaml

from dobjax import metrics, scenarios
from dobjax.params import paper_gains
from tuning import cost, gate, montecarlo, optimize, training, uncertainty
from tuning.flight_metrics import CHATTER_COLS, MARGIN_COLS
from tuning.gains_io import load_gains

HORIZON = 1.5  # longer than metrics.T_SKIP, so the bound-condition path is exercised
SETTLE = 0.5  # late window and failure onset (drawn in [0.5, 1.2] s) inside the flight


def _argv(out, steps, *extra):
    return ["--horizon", str(HORIZON), "--settle", str(SETTLE), "--seeds", "2", "--validate", "4",
            "--steps", str(steps), "--tune-filters", "--checkpoint-every", "2", "--out", str(out),
            "--no-progress", "--history", str(out) + ".history.json", *extra]


def _history(out):
    return json.loads(Path(str(out) + ".history.json").read_text())


def _interrupt_then_resume(argv, monkeypatch) -> int:
    """Run the tuner with `argv`, kill it right after its first checkpoint (step 2), check that
    nothing was written, then resume it; the resumed run's exit status."""
    real_save = optimize.save_checkpoint

    def save_then_die(*args, **kwargs):
        real_save(*args, **kwargs)
        raise KeyboardInterrupt

    monkeypatch.setattr(optimize, "save_checkpoint", save_then_die)
    with pytest.raises(KeyboardInterrupt):
        optimize.main(argv)
    out = Path(argv[argv.index("--out") + 1])
    assert not out.exists() and not out.with_name(out.stem + ".rejected.yaml").exists()
    monkeypatch.setattr(optimize, "save_checkpoint", real_save)
    return optimize.main(argv + ["--resume"])


def test_resume_after_interruption_gives_same_gains(tmp_path, monkeypatch):
    assert optimize.main(_argv(tmp_path / "a.yaml", 4)) == 0
    assert _interrupt_then_resume(_argv(tmp_path / "b.yaml", 4), monkeypatch) == 0

    a, b = load_gains(tmp_path / "a.yaml"), load_gains(tmp_path / "b.yaml")
    for name in a._fields:
        np.testing.assert_array_equal(np.asarray(getattr(a, name)), np.asarray(getattr(b, name)))
    assert [h["loss"] for h in _history(tmp_path / "a.yaml")] == \
        [h["loss"] for h in _history(tmp_path / "b.yaml")]
    assert not np.array_equal(a.k, paper_gains().k)  # it did move


def test_monitor_flights_pick_the_result_and_resume_bit_for_bit(tmp_path, monkeypatch):
    """`--monitor 2`: every accepted step's point is flown on monitor flights 3·2^29 + i, whose
    recorded loss is `cost.loss` there (computed here without the tuner's program); the gains
    written are the accepted point of lowest monitor loss; an interrupted run resumed from its
    checkpoint gives the same gains and the same monitor losses."""
    argv = lambda out, *x: _argv(out, 4, "--monitor", "2", *x)  # noqa: E731
    rc = optimize.main(argv(tmp_path / "a.yaml"))
    fname = {0: "{}.yaml", 1: "{}.rejected.yaml"}[rc]  # the gate's verdict on 4 flights: either
    hist = _history(tmp_path / "a.yaml")
    accepted = [h for h in hist if h["accepted"]]
    assert len(accepted) >= 2 and all("monitor_loss" not in h for h in hist if not h["accepted"])

    args = optimize.parse_args(argv(tmp_path / "x.yaml"))
    scen, cc, cfgs, _, paper, base = optimize.setup(args)
    cfg, nominal, spec, settle = scen["scenario1"]
    mon = (training.problem(cfg, cc, nominal, spec, settle, 0, 2, paper,
                            start=training.MONITOR_OFFSET),)
    on_monitor = jax.jit(lambda th: cost.loss(cfgs, cc, mon, optimize.to_gains(th, base))[0])
    for h in accepted:
        want = float(on_monitor({k: np.asarray(v) for k, v in h["theta"].items()}))
        assert h["monitor_loss"] == pytest.approx(want, rel=1e-9)
        assert h["monitor_loss"] != pytest.approx(h["loss"], rel=1e-6)  # other flights
    pick = min(accepted, key=lambda h: h["monitor_loss"])
    written = load_gains(tmp_path / fname.format("a"))
    picked = optimize.to_gains({k: np.asarray(v) for k, v in pick["theta"].items()}, base)
    for name in ("k", "l", "Ld", "eps", "a"):
        np.testing.assert_allclose(np.asarray(getattr(written, name)),
                                   np.asarray(getattr(picked, name)), rtol=1e-15)
    prov = yaml.safe_load((tmp_path / fname.format("a")).read_text())["provenance"]
    assert prov["best_step"] == pick["step"] and prov["monitor_loss_best"] == pick["monitor_loss"]
    assert prov["monitor_flights"] == [training.MONITOR_OFFSET, training.MONITOR_OFFSET + 2]

    assert _interrupt_then_resume(argv(tmp_path / "b.yaml"), monkeypatch) == rc
    b = load_gains(tmp_path / fname.format("b"))
    for name in written._fields:
        np.testing.assert_array_equal(np.asarray(getattr(written, name)),
                                      np.asarray(getattr(b, name)))
    assert [h.get("monitor_loss") for h in hist] == \
        [h.get("monitor_loss") for h in _history(tmp_path / "b.yaml")]


def test_monitor_training_and_validation_flights_are_disjoint():
    """Monitor flights 3·2^29 + i, training flights 2^30 + i, validation flights 0…N−1: no
    turbulence key in common (and --seeds, --monitor ≤ 2^29 keep the index ranges apart)."""
    cfg, nominal, spec, _ = training.scenario_spec(
        "scenario1", dict(uncertainty.load_spec(uncertainty.DEFAULT_SPEC)), 2.0, 1e-3, 1.0)
    raw = lambda k: {tuple(np.asarray(jax.random.key_data(x)).ravel()) for x in k}  # noqa: E731
    keys = [raw(training.draw_flights(spec, 0, start, 64, nominal)[1])
            for start in (0, training.TRAIN_OFFSET, training.MONITOR_OFFSET)]
    assert all(len(k) == 64 for k in keys)
    assert not (keys[0] & keys[1] or keys[0] & keys[2] or keys[1] & keys[2])
    assert training.TRAIN_OFFSET + training.MAX_FLIGHTS == training.MONITOR_OFFSET
    assert training.MONITOR_OFFSET + training.MAX_FLIGHTS - 1 <= np.iinfo(np.int32).max  # last index


def test_resample_trains_each_step_on_its_own_flights_and_resumes_bit_for_bit(tmp_path,
                                                                              monkeypatch):
    """`--resample`: step s trains on flights 2^30 + 2s + i (its recorded loss is `cost.loss` at
    its θ there, computed here without the tuner's program, and not the loss on step 0's
    flights); each step is judged against the best point flown on the same flights; an
    interrupted run resumed from its checkpoint gives the same gains and history."""
    argv = lambda out, *x: _argv(out, 4, "--resample", *x)  # noqa: E731
    rc = optimize.main(argv(tmp_path / "a.yaml"))
    fname = {0: "{}.yaml", 1: "{}.rejected.yaml"}[rc]
    hist = _history(tmp_path / "a.yaml")

    args = optimize.parse_args(argv(tmp_path / "x.yaml"))
    scen, cc, cfgs, _, paper, base = optimize.setup(args)
    cfg, nominal, spec, settle = scen["scenario1"]
    loss = jax.jit(lambda th, pr: cost.loss(cfgs, cc, pr, optimize.to_gains(th, base))[0])
    flights = [(training.problem(cfg, cc, nominal, spec, settle, 0, 2, paper,
                                 start=training.TRAIN_OFFSET + 2 * s),) for s in range(4)]
    theta = [{k: np.asarray(v) for k, v in h["theta"].items()} for h in hist]
    for s, h in enumerate(hist):
        assert h["loss"] == pytest.approx(float(loss(theta[s], flights[s])), rel=1e-9)
    assert all(hist[s]["loss"] != pytest.approx(float(loss(theta[s], flights[0])), rel=1e-6)
               for s in (1, 2, 3))
    # each step is compared with the best point so far, flown on that step's flights
    best = None
    for s, h in enumerate(hist):
        if best is not None:
            assert h["best_loss"] == pytest.approx(float(loss(theta[best], flights[s])),
                                                   rel=1e-9)
            assert h["accepted"] == (h["loss"] <= (1 + optimize.REJECT) * h["best_loss"])
        if h["accepted"] and (best is None or h["loss"] < h["best_loss"]):
            best = s
    prov = yaml.safe_load((tmp_path / fname.format("a")).read_text())["provenance"]
    assert prov["resample"] and prov["train_flights"] == [training.TRAIN_OFFSET,
                                                          training.TRAIN_OFFSET + 8]

    assert _interrupt_then_resume(argv(tmp_path / "b.yaml"), monkeypatch) == rc
    a, b = load_gains(tmp_path / fname.format("a")), load_gains(tmp_path / fname.format("b"))
    for name in a._fields:
        np.testing.assert_array_equal(np.asarray(getattr(a, name)), np.asarray(getattr(b, name)))
    assert [h["loss"] for h in hist] == [h["loss"] for h in _history(tmp_path / "b.yaml")]


def test_resume_refuses_a_different_run(tmp_path):
    optimize.main(_argv(tmp_path / "a.yaml", 2))
    with pytest.raises(ValueError, match="different run.*lr"):
        optimize.main(_argv(tmp_path / "a.yaml", 4, "--resume", "--lr", "0.5"))


def test_gate_rejects_gains_that_fail_it(tmp_path, capsys):
    """A chattering limit below the paper's own (0.5×; one step's best point is the start, so
    the tuned gains chatter 1.0× the paper's): the gate fails, --out is not written, the gains go
    to OUT.rejected.yaml with the failed check in their provenance, exit status 1."""
    out = tmp_path / "g.yaml"
    assert optimize.main(_argv(out, 1, "--max-chatter", "0.5")) == 1
    assert not out.exists()
    rejected = tmp_path / "g.rejected.yaml"
    prov = yaml.safe_load(rejected.read_text())["provenance"]
    assert prov["gate_passed"] is False
    assert prov["gate"]["scenario1: chattering"]["passed"] is False
    assert prov["gate"]["scenario1: tilt"]["passed"] is True
    assert "validation gate failed: scenario1: chattering" in capsys.readouterr().err


def test_tuner_takes_an_airframe_file_and_records_it(tmp_path):
    """`--airframe` flies (and validates on) the 1 kg example quadrotor instead of the paper's, and
    the gains file says so."""
    out = tmp_path / "f.yaml"
    frame = Path(__file__).parents[1] / "airframes" / "small_quad_1kg.yaml"
    rc = optimize.main(_argv(out, 1, "--airframe", str(frame), "--gate-scenario", "scenario2"))
    written = out if rc == 0 else tmp_path / "f.rejected.yaml"
    prov = yaml.safe_load(written.read_text())["provenance"]
    assert prov["airframe"]["params"]["m"] == 1.0
    assert prov["validation"]["scenario1"]["sat"]["paper"]["flights"] == 4
    # scenario 2 is flown by the gate but not trained on: only its divergence is checked
    assert prov["gate_scenario"] == ["scenario2"] and prov["scenario"] == ["scenario1"]
    assert prov["validation"]["scenario2"]["sat"]["tuned"]["flights"] == 4
    assert [k for k in prov["gate"] if k.startswith("scenario2")] == ["scenario2: divergence"]
    assert len([k for k in prov["gate"] if k.startswith("scenario1")]) == 4
    assert list(prov["uncertainty"]) == ["scenario1", "scenario2"]


@pytest.mark.parametrize("extra", [["--gate-scenario", "scenario1"],
                                   ["--gate-scenario", "scenario2", "--gate-scenario", "scenario2"],
                                   ["--gate-scenario", "scenario9"]])
def test_bad_gate_scenario_is_refused_before_flying(extra, tmp_path):
    with pytest.raises(ValueError, match="gate-scenario|unknown scenario"):
        optimize.main(_argv(tmp_path / "x.yaml", 1, *extra))


def test_tuner_exits_non_zero_when_no_step_improves(tmp_path, capsys):
    """A learning rate of 50 on log-gains throws every step far out: nothing beats the start,
    so nothing is written and the exit status is 1."""
    out = tmp_path / "n.yaml"
    assert optimize.main(_argv(out, 3, "--lr", "50", "--clip", "1000")) == 1
    assert not out.exists() and not (tmp_path / "n.rejected.yaml").exists()
    assert "every step was rejected" in capsys.readouterr().err


def _gate_report(diverged=(0, 0), chatter=(1.0, 1.0, 1.0), sat=(0.0, 0.0), tilted=(0, 0)):
    """A hand-made `gate.fly` report of one scenario (paper, tuned), the `sat` law; `tilted`:
    the flights only the paper's, only the tuned gains tilt past 25°, with 3 both do."""
    def figs(k):
        return dict(flights=100, diverged=k, divergence_ci95=[0, 1],
                    rms_late_mm=dict(mean=1, p50=1, p95=1, p99=1), tilt_deg=dict(p95=5, max=6),
                    heading_deg=dict(p50=0.5, p95=1.0),
                    chatter=[1.0, 1.0, 1.0], sat_frac=dict(mean=0, max=0), margin_min=[1, 1, 1],
                    bounds_hold=1.0)

    pair = dict(flights=90, paper=dict(chatter=[1.0] * 3, sat_frac=sat[0], max_tilt_deg=30.0),
                tuned=dict(chatter=list(chatter), sat_frac=sat[1], max_tilt_deg=40.0),
                tilted=dict(limit_deg=25.0, paper=3 + tilted[0], tuned=3 + tilted[1],
                            only_paper=tilted[0], only_tuned=tilted[1]))
    return {"sat": {"paper": figs(diverged[0]), "tuned": figs(diverged[1]), "paired": pair}}


def test_gate_figures_read_the_flights_kept_and_the_table_prints_the_heading():
    """Five flights, the last diverged: the heading's p50 / p95 are those of 1, 2, 3, 4° (2.5,
    and 3.85 by linear interpolation, by hand), not of the 100° the lost flight flew."""
    m = {c: np.ones(5) for c in CHATTER_COLS + MARGIN_COLS + ("sat_frac", "max_tilt_deg")}
    m |= dict(diverged=np.array([0, 0, 0, 0, 1]), rms_pos_m=np.full(5, 0.01),
              rms_psi_deg=np.array([4.0, 1.0, 3.0, 2.0, 100.0]))
    f = gate.figures(m)
    assert f["heading_deg"] == dict(p50=2.5, p95=pytest.approx(3.85))
    row = next(r for r in gate.table("s", {law: {"paper": f, "tuned": f} for law in gate.LAWS})
               .splitlines() if r.startswith("RMS heading"))
    assert row.split()[-3:] == ["2.50", "/", "3.85"]


def test_gate_pairs_the_flights_neither_gain_set_lost():
    """`gate.paired` reads only flights 1 and 3 here (the paper lost 0, the tuned gains lost 2):
    their means, the larger tilt, and the flights past 6° (paper 5°, 7°; tuned 15°, 17°), by
    hand."""
    def metrics_of(diverged, base):
        m = {c: base + np.arange(4.0) for c in CHATTER_COLS}
        return m | dict(diverged=np.array(diverged), sat_frac=base + np.arange(4.0),
                        max_tilt_deg=np.array([90.0, 5.0, 80.0, 7.0]) + base)

    pair = gate.paired(metrics_of([1, 0, 0, 0], 0.0), metrics_of([0, 0, 1, 0], 10.0), 6.0)
    assert pair["flights"] == 2
    assert pair["tilted"] == dict(limit_deg=6.0, paper=1, tuned=2, only_paper=0, only_tuned=1)
    assert pair["paper"]["chatter"] == [2.0] * 3 and pair["paper"]["sat_frac"] == 2.0
    assert pair["tuned"]["sat_frac"] == 12.0 and pair["tuned"]["max_tilt_deg"] == 17.0
    assert pair["paper"]["max_tilt_deg"] == 7.0


def test_gate_checks_divergence_against_the_paper():
    """One more divergence than the paper's fails; as many passes (hand-made figures); the
    relative checks read the paired figures (flights neither gain set diverged on)."""
    s1, s3 = scenarios.scenario1()[0], scenarios.scenario3()[0]

    def verdict(cfg, **kw):
        return {n: p for n, p, _ in gate.checks(_gate_report(**kw), cfg, 2.0, 0.02)}

    for tuned, ok in ((2, True), (3, False)):
        got = verdict(s1, diverged=(2, tuned))
        assert got["divergence"] is ok and got["tilt"] and got["chattering"] and got["bounds"]
    assert not verdict(s1, chatter=(1.0, 2.5, 1.0))["chattering"]
    assert "saturation" not in verdict(s1)
    assert verdict(s3, sat=(0.10, 0.119))["saturation"]
    assert not verdict(s3, sat=(0.10, 0.121))["saturation"]
    # tilt: the flights only one set tilts past 25° on, by the sign test. (only paper, only
    # tuned) = (0, 4): 1/16 of the sign patterns, passes; (0, 5): 1/32, fails at 5 %; (2, 6):
    # (1 + 8 + 28) / 256 = 0.145, passes; (1, 7): (1 + 8) / 256 = 0.035, fails
    for tilted, ok in (((0, 0), True), ((4, 0), True), ((0, 4), True), ((0, 5), False),
                       ((2, 6), True), ((1, 7), False)):
        assert verdict(s3, tilted=tilted)["tilt"] is ok, tilted


def test_training_and_validation_flights_are_disjoint_and_the_sweep_refies_validation(tmp_path):
    """Training flights are sweep flights 2^30 + i, validation flights are sweep flights 0…N−1:
    no turbulence key in common; and `python -m tuning.sweep` with the tuner's spec flies the
    validation flights with exactly the tuner's draws and the tuner's per-flight metrics."""
    cfg, nominal, spec, settle = training.scenario_spec(
        "scenario1", dict(uncertainty.load_spec(uncertainty.DEFAULT_SPEC)), 2.0, 1e-3, 1.0)
    n = 4
    _, k_train = training.draw_flights(spec, 0, training.TRAIN_OFFSET, 64, nominal)
    plants, k_val = training.draw_flights(spec, 0, 0, n, nominal)
    raw = lambda k: {tuple(np.asarray(jax.random.key_data(x)).ravel()) for x in k}  # noqa: E731
    assert not raw(k_train) & raw(k_val) and len(raw(k_train)) == 64

    gains = paper_gains()
    sweep_cfg = dataclasses.replace(cfg, disc="sat")
    res = montecarlo.run(sweep_cfg, nominal, {"paper": gains}, spec, n, seed=0, settle=settle)
    for name in ("m", "lam", "t_fail"):  # the same draws; the sharded program may round the
        # affine map of a uniform draw differently in the last bit
        np.testing.assert_allclose(res.draws[name], np.asarray(getattr(plants, name)), rtol=1e-15)
    stats, div = jax.vmap(lambda p, k: metrics.flight_stats(sweep_cfg, nominal, p, gains, k,
                                                            settle))(plants, k_val)
    mine = metrics.exact(stats, gains, cfg.dt * cfg.log_every)
    np.testing.assert_allclose(res.metrics["paper"]["rms_pos_m"], mine["rms_pos_m"], rtol=1e-12)
    np.testing.assert_allclose(res.metrics["paper"]["max_tilt_deg"], mine["max_tilt_deg"],
                               rtol=1e-12)
    assert not np.any(div)


def test_validate_horizon_gates_on_the_sweeps_flights(tmp_path):
    """With --validate-horizon H the gate flies H s flights with the spec's own failure onsets
    (here 1.5–2.5 s), as `tuning.sweep --horizon H` draws them; training keeps its 1.5 s
    flights with the onsets redrawn inside the first 70 % of its late window (0.5–1.2 s).
    Without the flag, or with H = --horizon, the gate flies the training scenarios."""
    vary = ["--vary", "t_fail=uniform:1.5,2.5"]
    args = optimize.parse_args(_argv(tmp_path / "g.yaml", 1) + vary + ["--validate-horizon", "3"])
    scen = optimize.setup(args)[0]
    gated = optimize.gate_scenarios(args, scen)
    cfg_t, nominal, spec_t, _ = scen["scenario1"]
    cfg_g, _, spec_g, settle_g = gated["scenario1"]
    assert (cfg_t.horizon, cfg_g.horizon, settle_g) == (HORIZON, 3.0, SETTLE)
    entries = uncertainty.apply_overrides(uncertainty.load_spec(args.spec), args.vary)
    swept, _ = uncertainty.active(entries, scenarios.scenario1(horizon=3.0)[0])  # tuning.sweep's
    assert uncertainty.spec_dict(spec_g) == uncertainty.spec_dict(swept)
    onsets = {name: np.asarray(training.draw_flights(s, 0, 0, 64, nominal)[0].t_fail)
              for name, s in (("train", spec_t), ("gate", spec_g))}
    assert 0.5 <= onsets["train"].min() and onsets["train"].max() <= 1.2
    assert 1.5 <= onsets["gate"].min() and onsets["gate"].max() <= 2.5
    for flag in ([], ["--validate-horizon", str(HORIZON)]):
        plain = optimize.parse_args(_argv(tmp_path / "p.yaml", 1) + vary + flag)
        assert optimize.gate_scenarios(plain, scen) is scen


def test_the_default_spec_is_recorded_relative_to_the_clone(tmp_path, monkeypatch):
    """A record names the built-in spec from the repository root, not the machine's absolute
    path, so `tune_robust --plots-only` reads it back in a clone anywhere; from outside the
    repository the path stays absolute, and both load the same spec."""
    root = uncertainty.DEFAULT_SPEC.parents[1]
    monkeypatch.chdir(root)
    inside = optimize.parse_args([]).spec
    assert inside == "tuning/default_uncertainty.yaml"
    monkeypatch.chdir(tmp_path)
    outside = optimize.parse_args([]).spec
    assert outside == str(uncertainty.DEFAULT_SPEC)
    assert uncertainty.load_spec(outside) == uncertainty.load_spec(root / inside)
