"""dobjax: differentiable closed-loop quadrotor simulation (DOB + command-filtered backstepping)."""

from dobjax import scenarios
from dobjax.params import Config, Gains, Params, paper_gains
from dobjax.sim import Trajectory, fold, rollout, simulate, simulate_batch

__version__ = "0.1.0"
__all__ = ["Config", "Gains", "Params", "Trajectory", "fold", "paper_gains", "rollout", "scenarios",
           "simulate", "simulate_batch"]
