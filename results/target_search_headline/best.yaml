k: [2.2988841892928398, 8.93835896093928, 15.544971585804326, 10.031676766436709, 1.6842660301728323,
  2.6711163804280713]
l: [1.3569543745784602, 24.95249270592441, 1.9452483639718368]
Ld: [3.7926833156967383, 6.713777194506044, 1.742263144846057, 2.8155175432393262, 6.801083309730128,
  7.8622038339798745]
a:
- [0.9639049308039519, 1.4288005726442619]
- [24.070709622974274, 10.802335953780707]
- [81.0357691669274, 21.15864006937143]
- [570.148058382194, 49.51194627221066]
- [1.0927550883932515, 1.3997440873449567]
- [33.70626123187975, 8.400032292487017]
eps: 0.3530665564695444
lead: 1.4994951070522373
cross: 1.0165334453169081
provenance:
  date: '2026-12-24T02:56:35+00:00'
  version: 0.1.0
  command: python -m experiments.target_search --gains results/tuning/tuned_gains.yaml --lost-budget results/tuning/tuned_gains.yaml
    --lost-margin 1 --seeds 96,16,192 --search-seed 4 --sigma0 0.07 --generations 10 --out results/target_search_headline
  start: results/tuning/tuned_gains.yaml
  lost_budget: results/tuning/tuned_gains.yaml
  lost_margin: 1
  search_seed: 4
  seeds: [96, 16, 192]
  horizon: 50.0
  allowed: {scenario2: 0, scenario3: 37}
  score: 0.7433987855911255
  generation: 10
  search:
    gate: []
    targets: [scenario1 late RMS mean, scenario1 late RMS p99]
    scenario1:
      lost: 0
      paper_lost: 0
      rms: [0.5658, 0.7434]
      chatter: [1.424, 1.185, 1.328]
      sat: [0.0109, 0.011]
      tilt_p95: 1.035
    scenario2:
      lost: 0
      paper_lost: 0
      rms: [0.9164, 0.9142]
      chatter: [1.92, 1.785, 1.73]
      sat: [0.0, 0.0]
      tilt_p95: 1.135
    scenario3:
      lost: 28
      paper_lost: 49
      rms: [0.9432, 1.0865]
      chatter: [1.616, 1.68, 1.916]
      sat: [0.0397, 0.0223]
      tilt_p95: 1.162
