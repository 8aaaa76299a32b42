# Default model uncertainty of `python -m tuning.sweep` (format: tuning/uncertainty.py).
# `R%` is relative to the scenario's nominal value; [lo, hi] are absolute bounds.
# Parameters that do not act in a scenario are left out of it (e.g. lag_pole in scenario 1,
# lam / t_fail / W6 / Cd in scenario 2, thrust_max and noise_scale outside scenario 3) and listed
# under "inactive" in summary.json. control_rate and control_delay are static (one run per value).
m: {uniform: 10%}             # mass, nominal 2.25 kg
I: {uniform: 10%}             # inertia, each axis independently, nominal (41.3, 42.2, 75.9) g m²
Cd: {uniform: 20%}            # drag coefficients, each axis, nominal 1.0
lam: {uniform: [0.5, 0.8]}    # front-rotor effectiveness after the failure (paper: 0.6)
t_fail: {uniform: [20, 40]}   # failure onset [s] (paper: 30 s)
W6: {uniform: [10, 30]}       # Dryden wind speed at 6 m [m/s] (paper: 20)
lag_pole: {uniform: [10, 40]} # rotor-lag pole [rad/s] (paper: 20), scenario 2
thrust_max: {uniform: 10%}    # per-rotor thrust limit [N] (nominal m g / 2: thrust-to-weight 2), scenario 3
noise_scale: {uniform: [0.5, 2.0]}  # factor on all four sensor-noise stds (Params.noise_std), scenario 3
