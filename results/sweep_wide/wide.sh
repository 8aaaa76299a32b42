# The uncertainty of the sweeps outside the spec, as tuning.sweep flags: every range of
# tuning/default_uncertainty.yaml widened. Sourced by run.sh, k2_back/run.sh and
# ../tuning_rho/run.sh.
WIDE=(--vary m=uniform:25% --vary I=uniform:25% --vary Cd=uniform:50% --vary lam=uniform:0.4,0.9
      --vary t_fail=uniform:10,45 --vary W6=uniform:5,40 --vary thrust_max=uniform:20%
      --vary noise_scale=uniform:0.25,3 --vary lag_pole=uniform:7,60)
