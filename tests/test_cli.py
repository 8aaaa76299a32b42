"""Every bad flag of every command-line tool: one-line `error: …`, exit status 2, nothing written.

Each row is (module, arguments, a fragment the message must contain); the tool runs in-process
through `tuning.io.cli_errors`, as `python -m module` does, in an empty folder holding only
`a_file.txt`, and the folder must be unchanged afterwards. Adding a case is adding a row.
"""

import importlib
import shlex

import pytest

from tuning.io import cli_errors

SWEEP = "--seeds 4 --horizon 1 --settle 0.5 --no-figures --quiet"
CASES = [
    # tuning.sweep
    ("tuning.sweep", "--seeds 0 --out out", "--seeds must be a positive number"),
    ("tuning.sweep", "--seeds 4 --chunk -8 --out out", "--chunk"),
    ("tuning.sweep", "--seeds 4 --batch 0 --out out", "--batch"),
    ("tuning.sweep", "--seeds 4 --devices 0 --out out", "--devices"),
    ("tuning.sweep", "--seeds 4 --devices 999 --out out", "--devices must be between 1 and"),
    ("tuning.sweep", "--seed -1 --out out", "--seed must be a non-negative number"),
    ("tuning.sweep", "--horizon -5 --out out", "--horizon"),
    ("tuning.sweep", "--horizon nan --out out", "--horizon"),
    ("tuning.sweep", "--horizon inf --out out", "--horizon"),
    ("tuning.sweep", "--horizon 1 --settle nan --out out", "--settle"),
    ("tuning.sweep", "--horizon 1 --settle 1 --out out", "--settle must be in [0, horizon=1)"),
    ("tuning.sweep", "--seeds 4", "--out is required"),
    ("tuning.sweep", f"{SWEEP} --out a_file.txt", "--out a_file.txt is a file"),
    ("tuning.sweep", f"{SWEEP} --out a_file.txt/sub", "is not writable"),
    ("tuning.sweep", f"{SWEEP} --gains missing.yaml --out out", "missing.yaml"),
    ("tuning.sweep", f"{SWEEP} --compare missing.yaml --out out", "missing.yaml"),
    ("tuning.sweep", f"{SWEEP} --vary m=uniform:-5% --out out", "--vary: m:"),
    ("tuning.sweep", f"{SWEEP} --scenario scenario9 --out out", "scenario9"),
    ("tuning.sweep", "--distributed --num-processes 2 --process-id 2 --out out",
     "--process-id must be non-negative and below --num-processes 2"),
    ("tuning.sweep", "--distributed --process-id -1 --out out", "--process-id"),
    ("tuning.sweep", "--distributed --num-processes 0 --out out", "--num-processes"),
    ("tuning.sweep", "--process-id 0 --out out", "--process-id needs --distributed"),
    ("tuning.sweep", "--num-processes 2 --out out", "need --distributed"),
    ("tuning.sweep", "--replot nowhere", "nowhere"),
    ("tuning.sweep", f"{SWEEP} --airframe missing.yaml --out out", "missing.yaml"),
    # tuning.optimize (nothing flies: every check comes before the first flight)
    ("tuning.optimize", "--alpha 0", "--alpha must be in (0, 1]"),
    ("tuning.optimize", "--alpha 1.5", "--alpha must be in (0, 1]"),
    ("tuning.optimize", "--w-tilt -1", "--w-tilt must be a non-negative"),
    ("tuning.optimize", "--w-chatter nan", "--w-chatter must be a non-negative"),
    ("tuning.optimize", "--w-bound inf", "--w-bound must be a non-negative"),
    ("tuning.optimize", "--safety -0.1", "--safety must be a non-negative"),
    ("tuning.optimize", "--safety 1.5", "--safety must be below 1"),
    ("tuning.optimize", "--max-tilt 0", "--max-tilt must be a positive"),
    ("tuning.optimize", "--max-chatter nan", "--max-chatter must be a positive"),
    ("tuning.optimize", "--max-saturation -1", "--max-saturation must be a positive"),
    ("tuning.optimize", "--lr 0", "--lr must be a positive"),
    ("tuning.optimize", "--regrow 0.5", "--regrow must be a finite number of at least 1"),
    ("tuning.optimize", "--horizon nan", "--horizon must be a positive"),
    ("tuning.optimize", "--seeds 0", "--seeds must be at least 1"),
    ("tuning.optimize", "--validate 0", "--validate must be at least 1"),
    ("tuning.optimize", "--steps 0", "--steps must be at least 1"),
    ("tuning.optimize", "--seed -1", "--seed must be non-negative"),
    ("tuning.optimize", "--monitor -1", "--monitor must be non-negative"),
    ("tuning.optimize", "--monitor 536870913", "--monitor must be at most 536870912"),
    ("tuning.optimize", "--tune-dlead", "--tune-dlead: --init paper leads no channel"),
    ("tuning.optimize", "--seeds 536870913", "--seeds must be at most 536870912"),
    ("tuning.optimize", "--resample --optimizer lm", "--resample needs a first-order"),
    ("tuning.optimize", "--resample --seeds 8 --steps 67108865",
     "--steps x --seeds must be at most 536870912"),
    ("tuning.optimize", "--scenario scenario1 --scenario scenario1", "--scenario given twice"),
    ("tuning.optimize", "--scenario scenario9", "scenario9"),
    ("tuning.optimize", "--settle 30 --horizon 25", "--settle must be below --horizon"),
    ("tuning.optimize", "--init missing.yaml", "missing.yaml"),
    ("tuning.optimize", "--spec missing.yaml", "missing.yaml"),
    ("tuning.optimize", "--vary m=uniform:-5%", "--vary: m:"),
    ("tuning.optimize", "--airframe missing.yaml", "missing.yaml"),
    ("tuning.optimize", "--out .", "is a folder"),
    ("tuning.optimize", "--resume --out t.yaml", "--resume: no checkpoint"),
    # experiments: the paper's scenarios, the sensitivity map and the gradient-vs-CMA-ES study
    ("experiments.sensitivity", "--lead 0", "--lead must be positive"),
    ("experiments.tilt_check", "--flights missing.csv", "missing.csv"),
    ("experiments.replay", "missing.yaml --scenario scenario1 --flight 0", "missing.yaml"),
    ("experiments.replay", "--sweep missing --flight 0", "--sweep missing: no sweep.json"),
    ("experiments.replay", "--flight 0", "give either a gains file or --sweep DIR"),
    ("experiments.tilt_check", "--subset 0", "--subset and --draws must be at least 1"),
    ("experiments.scenario1", "--horizon 0 --out out", "--horizon"),
    ("experiments.scenario1", "--horizon nan --out out", "--horizon"),
    ("experiments.scenario1", "--seed -2 --out out", "--seed"),
    ("experiments.scenario1", "--horizon 0.0015 --out out", "horizon"),  # dt does not divide it
    ("experiments.scenario1", "--horizon 1 --gains missing.yaml --out out", "missing.yaml"),
    ("experiments.scenario1", "--horizon 1 --out a_file.txt", "--out a_file.txt is a file"),
    ("experiments.scenario2", "--horizon -1 --out out", "--horizon"),
    ("experiments.scenario2", "--horizon 1 --out a_file.txt/sub", "is not writable"),
    ("experiments.scenario2", "--horizon 1 --airframe missing.yaml --out out", "missing.yaml"),
    ("experiments.scenario3", "--horizon 0 --out out", "--horizon"),
    ("experiments.scenario3", "--seed -1 --out out", "--seed"),
    ("experiments.scenario3", "--horizon 1 --out a_file.txt", "--out a_file.txt is a file"),
    ("experiments.scenario3", "--grid --seeds 0 --out out", "--seeds"),
    ("experiments.scenario3", "--grid --grid-horizon nan --out out", "--grid-horizon"),
    ("experiments.scenario3", "--grid --rates 250 -1 --out out", "--rates"),
    ("experiments.scenario3", "--grid --noise -1 --out out", "--noise"),
    ("experiments.scenario3", "--grid --twr 0 --out out", "--twr"),
    ("experiments.gradient_vs_cmaes", "--seeds 0 --out out", "--seeds"),
    ("experiments.gradient_vs_cmaes", "--holdout 0 --out out", "--holdout"),
    ("experiments.gradient_vs_cmaes", "--horizon inf --out out", "--horizon"),
    ("experiments.gradient_vs_cmaes", "--budget 0 --out out", "--budget"),
    ("experiments.gradient_vs_cmaes", "--sigma0 nan --out out", "--sigma0"),
    ("experiments.gradient_vs_cmaes", "--eval-every -1 --out out", "--eval-every"),
    ("experiments.gradient_vs_cmaes", "--repeats 0 --out out", "--repeats"),
    ("experiments.gradient_vs_cmaes", "--ratio-reps 0 --out out", "--ratio-reps"),
    # benchmarks (they print; nothing may be written either)
    ("benchmarks.gradients", "--sizes 10x64 5x0", "--sizes must be sizes like 10x64"),
    ("benchmarks.gradients", "--sizes 10", "--sizes"),
    ("benchmarks.gradients", "--memory 5x-8", "--memory"),
    ("benchmarks.gradients", "--repeat 0", "--repeat"),
    ("benchmarks.gradients", "--per-block 64 0", "--per-block must be a positive number"),
    ("benchmarks.gradients", "--kernels -1", "--kernels must be a non-negative number"),
    ("benchmarks.sweep", "--flights 0", "--flights"),
    ("benchmarks.sweep", "--horizon nan", "--horizon"),
    ("benchmarks.sweep", "--max-devices 0", "--max-devices"),
    ("benchmarks.sweep", "--batches 16 0", "--batches"),
    ("benchmarks.throughput", "--horizon 0", "--horizon"),
    ("benchmarks.throughput", "--batches 1 0", "--batches"),
    ("benchmarks.throughput", "--repeats -1", "--repeats"),
    ("benchmarks.throughput", "--numpy-horizon 0", "--numpy-horizon"),
    ("benchmarks.layout", "--batch 0", "--batch"),
    ("benchmarks.layout", "--rounds -1", "--rounds"),
]


def _snapshot(folder):
    return {p.relative_to(folder).as_posix(): p.read_bytes() if p.is_file() else None
            for p in folder.rglob("*")}


@pytest.mark.parametrize("module, argv, fragment", CASES,
                         ids=[f"{m}: {a}" for m, a, _ in CASES])
def test_bad_flag_is_one_line_exit_2_and_writes_nothing(module, argv, fragment, tmp_path,
                                                         monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "a_file.txt").write_text("not a folder\n")
    before = _snapshot(tmp_path)
    main = importlib.import_module(module).main
    with pytest.raises(SystemExit) as exc:
        cli_errors(lambda: main(shlex.split(argv)))
    err = capsys.readouterr().err
    assert exc.value.code == 2, err
    assert err.startswith("error: ") and err.count("\n") == 1, err
    assert fragment in err, err
    assert _snapshot(tmp_path) == before
