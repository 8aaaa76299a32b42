"""Monte-Carlo sweeps: determinism, chunk and device invariance, bad specs, sampling, statistics."""

import csv
import itertools
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import dobjax
from dobjax import scenarios
from tuning import flight_metrics, montecarlo, stats, sweep, sweep_io, uncertainty
from tuning.constraints import bound_margins
from tuning.gains_io import save_gains
from tuning.io import cli_errors

ROOT = Path(__file__).resolve().parents[1]
# Subprocess timeouts only catch a hang: a loaded 2-core machine starts JAX in minutes.
N, HORIZON, SETTLE = 12, 1.5, 0.5
ARGS = ["--seeds", str(N), "--horizon", str(HORIZON), "--settle", str(SETTLE), "--batch", "2",
        "--x64", "--quiet"]


def _rows(folder):
    with open(Path(folder) / "flights.csv") as fh:
        return list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Three in-process runs (chunk 12 twice, chunk 4) of the paper gains vs a second set."""
    tmp = tmp_path_factory.mktemp("sweep")
    second = tmp / "baseline_gains.yaml"
    save_gains(second, scenarios.baseline_gains(), {"note": "ref. [32] gains, for the test"})
    common = ARGS + ["--compare", str(second)]
    out = {}
    for name, chunk in (("a", 12), ("b", 12), ("c", 4)):
        out[name] = tmp / name
        assert sweep.main(common + ["--chunk", str(chunk), "--out", str(out[name])]) == 0
    return out


def test_same_seeds_give_a_bitwise_identical_summary(runs):
    assert (runs["a"] / "summary.json").read_bytes() == (runs["b"] / "summary.json").read_bytes()
    assert (runs["a"] / "flights.csv").read_bytes() == (runs["b"] / "flights.csv").read_bytes()


def test_chunk_size_does_not_change_any_flight(runs):
    assert (runs["a"] / "flights.csv").read_bytes() == (runs["c"] / "flights.csv").read_bytes()
    assert json.loads((runs["c"] / "run.json").read_text())["chunk"] == 4


def test_a_chunk_is_at_least_two_groups_per_device():
    """XLA inlines a loop of one trip and fuses it with its surroundings, so a chunk of one group
    per device would fly other last bits than a chunk of several."""
    assert montecarlo.chunk_size(12, 4, 4, 1) == 8  # one group of 4 asked for: two
    assert montecarlo.chunk_size(12, 4, 2, 1) == 4  # two groups of 2
    assert montecarlo.chunk_size(12, 5, 2, 1) == 6  # rounded up to whole groups
    assert montecarlo.chunk_size(3, 256, 16, 2) == 64  # 3 flights, two groups on each device
    assert montecarlo.chunk_size(4096, 256, 16, 2) == 256


def test_a_short_sweep_is_flown_narrower_not_padded():
    """The vmap width is `--batch` where n fills two groups of it on every device, else
    ⌈n / (2 devices)⌉: a 16-flight sweep on 2 devices flies 16 flights, not 2 × 64 × 2."""
    assert montecarlo.width(4096, 64, 2) == 64
    assert montecarlo.width(256, 64, 2) == 64  # exactly two groups of 64 on each device
    assert montecarlo.width(200, 64, 2) == 50
    assert montecarlo.width(16, 64, 2) == 4
    assert montecarlo.width(3, 64, 2) == 1
    assert montecarlo.width(12, 2, 1) == 2  # a --batch below the cap is kept
    assert montecarlo.chunk_size(16, 256, montecarlo.width(16, 64, 2), 2) == 16


def test_outputs(runs):
    rows = _rows(runs["a"])
    assert len(rows) == 2 * N and {r["gains"] for r in rows} == {"paper", "baseline_gains"}
    assert set(flight_metrics.METRICS) <= set(rows[0])
    assert {"m", "I_x", "Cd_z", "lam", "W6"} <= set(rows[0])
    summary = json.loads((runs["a"] / "summary.json").read_text())
    assert summary["inactive"] == ["lag_pole", "thrust_max", "noise_scale"]  # scenario 1: no lag,
    # no motor saturation, no sensor noise
    paper = summary["gains"]["paper"]
    assert paper["flights"] == N and paper["diverged"] == 0
    rms = np.array([float(r["rms_pos_m"]) for r in rows if r["gains"] == "paper"])
    assert paper["metrics"]["rms_pos_m"]["max"] == rms.max()
    assert summary["comparison"]["b"] == "baseline_gains"
    for name in ("hist_errors.png", "error_vs_params.png", "compare.png"):
        assert (runs["a"] / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_flights_csv_round_trip(runs):
    text = (runs["a"] / "flights.csv").read_text()
    result = sweep_io.read_flights(runs["a"] / "flights.csv")
    spec = tuple((p, None) for p in uncertainty.PARAMS if p in result.draws)
    assert sweep_io.flights_csv(result, spec) == text


def test_sharded_over_four_devices_equals_unsharded(runs, tmp_path):
    """4 forced CPU devices in a subprocess (the device count is fixed when JAX starts).

    Draws and divergence flags are identical; the error metrics agree to float64 rounding, not
    bitwise: XLA compiles the SPMD program with other fusions, and FMA contraction inside a fusion
    changes the last bit (tuning/sweep.py docstring, "Device count").
    """
    second = tmp_path / "baseline_gains.yaml"
    save_gains(second, scenarios.baseline_gains())
    env = dict(os.environ, XLA_FLAGS="--xla_force_host_platform_device_count=4")
    cmd = [sys.executable, "-m", "tuning.sweep", *ARGS, "--compare", str(second), "--chunk", "8",
           "--out", str(tmp_path / "d4")]
    proc = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    assert json.loads((tmp_path / "d4" / "run.json").read_text())["devices"] == 4
    _assert_same_flights(_rows(runs["a"]), _rows(tmp_path / "d4"))
    assert (json.loads((tmp_path / "d4" / "summary.json").read_text())["gains"]["paper"]["diverged"]
            == json.loads((runs["a"] / "summary.json").read_text())["gains"]["paper"]["diverged"])


def test_the_sweep_benchmark_forces_its_devices_after_the_command_line_set_up_jax():
    """`cli_errors` configures JAX before `main` runs; the benchmark still gets its 2 devices."""
    cmd = [sys.executable, "-m", "benchmarks.sweep", "--flights", "64", "--horizon", "0.05",
           "--max-devices", "2", "--batches", "16"]
    env = {k: v for k, v in os.environ.items() if k != "JAX_NUM_CPU_DEVICES"}
    proc = subprocess.run(cmd, cwd=ROOT, env=dict(env, DOBJAX_CACHE_DIR=""), capture_output=True,
                          text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = [ln.split() for ln in proc.stdout.splitlines() if ln and ln.split()[0].isdigit()]
    assert [(r[0], r[1], r[2]) for r in rows] == [("1", "16", "64"), ("1", "16", "16"),
                                                   ("1", "16", "256"), ("2", "16", "64")]
    assert all(float(r[5]) > 0 for r in rows)  # flights/s


def _assert_same_flights(one, other):
    """Draws and flags identical, metrics to float64 rounding (see the sharded test)."""
    assert len(one) == len(other)
    exact = ["flight", "gains", "diverged"] + [c for c, _, _ in uncertainty.columns(
        uncertainty.active(uncertainty.load_spec(uncertainty.DEFAULT_SPEC), dobjax.Config())[0])]
    for r1, r2 in zip(one, other, strict=True):
        assert [r1[c] for c in exact] == [r2[c] for c in exact]
        a = np.array([float(r1[c]) for c in flight_metrics.METRICS])
        b = np.array([float(r2[c]) for c in flight_metrics.METRICS])
        np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-12)


@pytest.mark.slow
def test_two_processes_under_jax_distributed(runs, tmp_path):
    """`--distributed`: two local processes (one CPU device each, gloo) act as two hosts."""
    import socket

    second = tmp_path / "baseline_gains.yaml"
    save_gains(second, scenarios.baseline_gains())
    with socket.socket() as sock:
        sock.bind(("localhost", 0))
        port = sock.getsockname()[1]
    env = dict(os.environ, JAX_COORDINATOR_ADDRESS=f"localhost:{port}", JAX_NUM_CPU_DEVICES="1")
    env.pop("XLA_FLAGS", None)  # one device per process (`tuning.io.configure_jax` keeps it)
    procs = [subprocess.Popen([sys.executable, "-m", "tuning.sweep", *ARGS, "--compare",
                               str(second), "--chunk", "8", "--out", str(tmp_path / "mh"),
                               "--distributed", "--num-processes", "2", "--process-id", str(i)],
                              cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True) for i in range(2)]
    for p in procs:
        _, err = p.communicate(timeout=900)
        assert p.returncode == 0, err
    run = json.loads((tmp_path / "mh" / "run.json").read_text())
    assert run["processes"] == 2 and run["devices"] == 2
    _assert_same_flights(_rows(runs["a"]), _rows(tmp_path / "mh"))


def test_metrics_match_a_stored_trajectory(runs):
    """The on-the-fly reductions against NumPy on `dobjax.simulate`'s full trajectory of the same
    perturbed plant flown by a controller on the nominal model."""
    row = _rows(runs["a"])[0]
    cfg, nominal, gains = scenarios.get("scenario1", horizon=HORIZON)
    draws = {"m": float(row["m"]), "lam": float(row["lam"]), "t_fail": float(row["t_fail"]),
             "W6": float(row["W6"])}
    for f in ("I", "Cd"):
        draws[f] = np.array([float(row[f"{f}_{ax}"]) for ax in "xyz"])
    params = nominal._replace(**draws)
    key = montecarlo.flight_keys(0, 0)[1]
    traj = jax.tree.map(np.asarray, dobjax.simulate(cfg, params, gains, key, model_params=nominal))
    win = traj.t >= SETTLE - 1e-9
    e = np.stack([params.x1d[0] - traj.X[:, 0], params.x1d[1] - traj.X[:, 1],
                  params.x5d[0] - traj.X[:, 8]], axis=1)[win]
    epsi = np.degrees((params.x5d[1] - traj.X[win, 9] + np.pi) % (2 * np.pi) - np.pi)
    late = traj.t >= 1.0
    expect = {
        "rms_pos_m": np.sqrt(np.mean(np.sum(e**2, axis=1))),
        "max_pos_m": np.max(np.linalg.norm(e, axis=1)),
        "rms_z_m": np.sqrt(np.mean(e[:, 2] ** 2)),
        "rms_psi_deg": np.sqrt(np.mean(epsi**2)),
        "max_tilt_deg": np.degrees(np.max(np.abs(traj.X[:, 4:6]))),
        "dob_dz_N": np.max(np.abs(traj.d - traj.dhat)[late, 4]),
    }
    margins = np.asarray(bound_margins(traj, gains, nominal))
    expect.update(zip(flight_metrics.MARGIN_COLS, margins, strict=True))
    for name, value in expect.items():
        assert float(row[name]) == pytest.approx(value, rel=1e-9, abs=1e-12), name


# ---------------------------------------------------------------- interrupted and resumed sweeps


def _interrupt_after(monkeypatch, last: int, flown: list):
    """Make the sweep die (KeyboardInterrupt, as from a kill) right after chunk `last` is saved;
    every chunk saved is appended to `flown`."""
    real = sweep_io.ChunkStore.save

    def save(self, c, draws, metrics):
        real(self, c, draws, metrics)
        flown.append(c)
        if c == last:
            raise KeyboardInterrupt

    monkeypatch.setattr(sweep_io.ChunkStore, "save", save)


def _resume_argv(runs, out, *extra):
    """The arguments of run "c" (12 flights in 3 chunks of 4) into `out`."""
    second = runs["c"].parent / "baseline_gains.yaml"
    return ARGS + ["--compare", str(second), "--chunk", "4", "--out", str(out), *extra]


@pytest.mark.parametrize("last", [0, 2])
def test_killed_sweep_resumes_to_bitwise_identical_outputs(runs, tmp_path, monkeypatch, last):
    """Killed after chunk 0 (two to go) or after the last chunk (results not yet written): the
    resumed run flies only the missing chunks and writes what an uninterrupted run writes."""
    out, flown = tmp_path / "killed", []
    with monkeypatch.context() as patch:
        _interrupt_after(patch, last, flown)
        with pytest.raises(KeyboardInterrupt):
            sweep.main(_resume_argv(runs, out))
    assert flown == list(range(last + 1)) and not (out / "flights.csv").exists()
    flown.clear()
    _interrupt_after(monkeypatch, -1, flown)  # count only
    assert sweep.main(_resume_argv(runs, out, "--resume")) == 0
    assert flown == list(range(last + 1, 3))
    for name in ("flights.csv", "summary.json"):
        assert (out / name).read_bytes() == (runs["c"] / name).read_bytes(), name
    run = json.loads((out / "run.json").read_text())
    assert run["chunks_resumed"] == last + 1 and run["flights_flown"] == 2 * 4 * (2 - last)


@pytest.mark.parametrize("change, named", [(["--seed", "1"], "seed: 0 there, 1 now"),
                                           (["--batch", "1"], "batch"),
                                           ("gains file edited", "gains_values.baseline_gains.k")])
def test_resume_refuses_a_different_sweep(runs, tmp_path, capsys, change, named):
    out = tmp_path / "done"
    shutil.copytree(runs["c"], out)
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    argv = _resume_argv(runs, out, "--resume")
    if change == "gains file edited":
        edited = tmp_path / "gains" / "baseline_gains.yaml"
        edited.parent.mkdir()
        save_gains(edited, scenarios.baseline_gains()._replace(k=np.full(6, 2.0)))
        argv[argv.index("--compare") + 1] = str(edited)
    else:
        argv += change
    with pytest.raises(SystemExit) as exc:
        cli_errors(lambda: sweep.main(argv))
    err = capsys.readouterr().err
    assert exc.value.code == 2 and err.count("\n") == 1 and named in err, err
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before


def test_fresh_run_removes_the_outputs_of_an_earlier_one(runs, tmp_path, monkeypatch):
    """A new sweep (another seed) into a folder of finished results, killed after its first chunk:
    no result file of the old sweep is left, and only the new sweep's chunk is stored."""
    out = tmp_path / "reused"
    shutil.copytree(runs["c"], out)
    _interrupt_after(monkeypatch, 0, [])
    with pytest.raises(KeyboardInterrupt):
        sweep.main(_resume_argv(runs, out, "--seed", "1"))
    left = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    assert left == ["chunks/00000.npz", "sweep.json"]
    assert json.loads((out / "sweep.json").read_text())["seed"] == 1


BAD_SPECS = {
    "unknown parameter": "mass: {uniform: 10%}\n",
    "lo > hi": "lam: {uniform: [0.8, 0.5]}\n",
    "not YAML": "m: {uniform: [1, 2\n",
    "negative spread": "m: {uniform: -5%}\n",
    "unknown distribution": "m: {lognormal: 10%}\n",
    "outside the domain": "lam: {uniform: [0.5, 1.2]}\n",
    "not a mapping": "- m\n- I\n",
}


def _fails_cleanly(argv, out, capsys):
    with pytest.raises(SystemExit) as exc:
        cli_errors(lambda: sweep.main(argv))
    assert exc.value.code != 0
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1, err
    assert not out.exists()
    return err


@pytest.mark.parametrize("case", sorted(BAD_SPECS))
def test_bad_spec_is_one_line_and_writes_nothing(case, tmp_path, capsys):
    spec = tmp_path / "spec.yaml"
    spec.write_text(BAD_SPECS[case])
    out = tmp_path / "out"
    err = _fails_cleanly(ARGS + ["--spec", str(spec), "--out", str(out)], out, capsys)
    assert "spec.yaml" in err


@pytest.mark.parametrize("argv", [["--seeds", "-4"], ["--chunk", "0"], ["--vary", "m=uniform:9,1"],
                                  ["--vary", "rho=uniform:10%"], ["--settle", "5"],
                                  ["--gains", "no_such_gains.yaml"]])
def test_bad_arguments_are_one_line_and_write_nothing(argv, tmp_path, capsys):
    out = tmp_path / "out"
    _fails_cleanly(ARGS + argv + ["--out", str(out)], out, capsys)


def test_bad_spec_exit_status_from_the_command_line(tmp_path):
    spec = tmp_path / "spec.yaml"
    spec.write_text(BAD_SPECS["unknown parameter"])
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, "-m", "tuning.sweep", "--spec", str(spec), "--out",
                           str(out)], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "unknown parameter" in proc.stderr
    assert not out.exists()


def test_sampling_statistics():
    entries = uncertainty.parse_mapping(
        {"m": {"uniform": "10%"}, "I": {"normal": "5%"}, "lam": {"uniform": [0.5, 0.8]},
         "t_fail": {"normal": [30, 4]}}, "test")
    spec = tuple((p, entries[p]) for p in uncertainty.PARAMS if p in entries)
    nominal = dobjax.Params()
    n = 800
    keys = jax.vmap(lambda i: jax.random.fold_in(jax.random.key(3), i))(jnp.arange(n))
    d = jax.tree.map(np.asarray, jax.vmap(lambda k: uncertainty.sample(spec, k, nominal))(keys))
    m0, I0 = nominal.m, np.asarray(nominal.I)
    assert d["m"].shape == (n,) and d["I"].shape == (n, 3)
    assert np.all((d["m"] >= 0.9 * m0) & (d["m"] <= 1.1 * m0))
    sd_m = 0.1 * m0 / math.sqrt(3)  # std of U(0.9 m0, 1.1 m0)
    assert abs(d["m"].mean() - m0) < 4 * sd_m / math.sqrt(n)
    assert d["m"].std() == pytest.approx(sd_m, rel=0.1)
    assert np.all((d["lam"] >= 0.5) & (d["lam"] <= 0.8))
    assert abs(d["lam"].mean() - 0.65) < 4 * 0.3 / math.sqrt(12 * n)
    assert np.all(np.abs(d["I"] / I0 - 1) <= 3 * 0.05 + 1e-12)  # truncated at ±3σ
    assert np.all(np.abs(d["I"].mean(axis=0) / I0 - 1) < 4 * 0.05 / math.sqrt(n))
    assert d["t_fail"].std() == pytest.approx(4 * 0.986, rel=0.1)  # std of N(0,1) cut at ±3
    assert abs(np.corrcoef(d["I"][:, 0], d["I"][:, 1])[0, 1]) < 0.15  # axes drawn independently
    # Dropping a parameter leaves the others' draws unchanged (one stream per parameter name).
    fewer = tuple(e for e in spec if e[0] != "I")
    d2 = jax.vmap(lambda k: uncertainty.sample(fewer, k, nominal))(keys)
    np.testing.assert_array_equal(np.asarray(d2["m"]), d["m"])


def test_cli_overrides():
    base = uncertainty.load_spec(uncertainty.DEFAULT_SPEC)
    new = uncertainty.apply_overrides(base, ["m=normal:5%", "W6=none", "lam=uniform:0.4,0.6"])
    assert "W6" not in new and new["m"] == uncertainty.Dist("normal", 1.0, 0.05, True)
    assert new["lam"] == uncertainty.Dist("uniform", 0.4, 0.6, False)


@pytest.mark.parametrize("k, n", [(0, 10), (1, 10), (5, 10), (3, 4096), (4096, 4096)])
def test_wilson_interval_inverts_the_score_test(k, n):
    """The Wilson interval is {p : |k/n − p| ≤ z √(p(1 − p)/n)}: both ends are roots of
    (k/n − p)² = z² p(1 − p)/n, points just inside pass the test and points just outside fail."""
    z = statistics.NormalDist().inv_cdf(0.975)

    def excess(p):  # > 0: the score test rejects p
        return (k / n - p) ** 2 - z * z * p * (1 - p) / n

    lo, hi = stats.wilson_interval(k, n)
    assert 0 <= lo < k / n < hi <= 1 or (k in (0, n) and lo <= k / n <= hi)
    for end, inward in ((lo, 1), (hi, -1)):
        assert excess(end) == pytest.approx(0, abs=1e-15)
        if 0 < end < 1:
            assert excess(end + inward * 1e-6) < 0 < excess(end - inward * 1e-6)


@pytest.mark.parametrize("n", range(9))
def test_sign_test_counts_the_sign_patterns(n):
    """P(B ≥ b) for B ~ Binomial(n, 1/2) is the share of the 2^n patterns of n signs with at
    least b pluses: counted one by one, for every split of n discordant pairs."""
    patterns = list(itertools.product((0, 1), repeat=n))
    for b in range(n + 1):
        share = sum(sum(s) >= b for s in patterns) / len(patterns)
        assert stats.sign_test(b, n - b) == pytest.approx(share, rel=1e-15)
    assert stats.sign_test(0, n) == 1.0


def test_wilson_interval_by_hand():
    z2 = 1.959963984540054**2
    assert stats.wilson_interval(0, 10) == pytest.approx((0.0, z2 / (10 + z2)))  # 0.2775
    assert stats.wilson_interval(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)


def test_describe_by_hand():
    s = stats.describe(np.arange(1, 101))
    assert s == pytest.approx(dict(mean=50.5, std=math.sqrt((100**2 - 1) / 12), min=1, p50=50.5,
                                   p95=95.05, p99=99.01, max=100))
    assert stats.describe(np.array([])) is None
