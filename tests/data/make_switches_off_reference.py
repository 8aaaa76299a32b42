"""Record the switches-off reference flights of tests/test_switches_off.py (float64).

    python tests/data/make_switches_off_reference.py

First made with the code from before issue 8 (motor saturation, sensor noise, discrete-time
control), so a test can check that with every new switch off scenarios 1 and 2 fly bit for bit as
they did; re-recorded (git log) only where a change of arithmetic moved float64's last bits.
"""

import io
from pathlib import Path

import jax
import numpy as np

from tuning.io import write_atomic, xla_flags

jax.config.update("jax_enable_x64", True)
xla_flags()  # the XLA:CPU flags the tests run with (tests/conftest.py): they move the last bits

from dobjax import scenarios, simulate  # noqa: E402

FLIGHTS = {  # name: (scenario, overrides, seed)
    "scenario1": ("scenario1", {"horizon": 2.0, "log_every": 1}, 0),
    "scenario2": ("scenario2", {"horizon": 2.0}, 0),
}


def main() -> None:
    arrays = {}
    for name, (scenario, overrides, seed) in FLIGHTS.items():
        traj = simulate(*scenarios.get(scenario, **overrides), jax.random.PRNGKey(seed))
        for field, value in traj._asdict().items():
            arrays[f"{name}/{field}"] = np.asarray(value)
    buf = io.BytesIO()
    np.savez_compressed(buf, **arrays)
    write_atomic(Path(__file__).with_name("switches_off_reference.npz"), buf.getvalue())


if __name__ == "__main__":
    main()
