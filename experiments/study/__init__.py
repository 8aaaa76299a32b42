"""Does the gradient pay? The tuner's own optimizers against CMA-ES on the robust problem.

`python -m experiments.gradient_vs_cmaes` (its CLI is `cli`). One part per module:
- `problem`: the robust tuning problem, built by the tuner's own `optimize.setup` (plant draws,
  the failure inside the horizon, safety penalties), and its held-out flights;
- `budget`: flight-second accounting, ρ (the price of a derivative in forward passes) measured in
  the same run, and "flights to reach a target";
- `runners`: one run of a tuner optimizer through `optimize.descent_step` (Adam, L-BFGS, LM, as
  `tuning.optimize` ships them), one CMA-ES run, and the race that interleaves them;
- `diagnostics`: the condition number of JᵀJ and the gradient's spread across flight draws;
- `report`: the table, the figures and results.json.
"""
