"""Where scenario 3's velocity noise costs the fast chain its flights (a prototype study).

`run.sh` flies every variant: in a worktree with `prototype.patch` applied, one variant per
process (the patch reads its switches from the environment when it is imported), e.g.

    CLEAN=cross PYTHONPATH=. python noise_paths.py NAME 128 s3 ['{"control_delay": 0}']

Flies flights 0..N-1 of the sweeps (50 s, sat law) for the paper's gains, the headline and the
headline with its H2–H4 chain × 1.3, and appends their per-flight metrics to results.pkl beside
this file, keyed by NAME. `s3` flies scenario 3 only, `all` scenarios 1, 2 and 3; the JSON
object, scenario 3's own overrides.
"""
import json
import pickle
import sys
from pathlib import Path

from tuning import io as tio

tio.configure_jax()
from experiments import sensitivity as S  # noqa: E402
from tuning import gains_io  # noqa: E402

HERE = Path(__file__).parent
name, n, which = sys.argv[1], int(sys.argv[2]), sys.argv[3]
head = gains_io.load_gains("results/tuning/tuned_gains.yaml")
sets = {"paper": None, "head": head, "chain1.3": S.chain(head, [1.3])["H2-H4 w_n x1.3"]}
overrides = json.loads(sys.argv[4]) if len(sys.argv) > 4 else {}
scens = ["scenario3"] if which == "s3" else ["scenario1", "scenario2", "scenario3"]
out = {scen: S.fly(scen, sets, n, 50.0, **(overrides if scen == "scenario3" else {}))
       for scen in scens}
path = HERE / "results.pkl"
done = pickle.loads(path.read_bytes()) if path.exists() else {}
done[name] = out
path.write_bytes(pickle.dumps(done))
print(name, "done", flush=True)
