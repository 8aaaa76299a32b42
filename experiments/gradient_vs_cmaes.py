"""Does the gradient pay? The tuner's optimizers (Adam, L-BFGS, Levenberg–Marquardt) against
CMA-ES at equal flight budget on the robust tuning problem: `experiments.study` (the CLI is
`experiments.study.cli`).

    python -m experiments.gradient_vs_cmaes [--sizes 16 28] [--budget FLIGHT_S] ...
"""

import sys

from experiments.study.cli import main
from tuning.io import cli_errors

if __name__ == "__main__":
    sys.exit(cli_errors(main))
