k: [2.0702953338623047, 7.700447082519533, 16.120822906494144, 11.069925308227539, 1.9428906440734863,
  2.6595163345336914]
l: [1.3070839643478394, 23.538553237915043, 2.119044780731201]
Ld: [3.356657266616821, 6.1988701820373535, 1.769797921180725, 3.3195548057556152, 7.317409992218018,
  4.162725448608398]
a:
- [0.8469713926315308, 1.2873296737670898]
- [31.952991485595707, 13.36890888214111]
- [107.2479782104492, 24.39773750305176]
- [711.2780151367185, 62.148227691650405]
- [0.9364152550697327, 1.4478437900543213]
- [34.860958099365234, 8.573884963989256]
eps: 0.37803226709365845
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T16:05:19+00:00'
  version: 0.1.0
  command: python -m experiments.target_search --aim scenario3 --ceiling 0.526 --seeds 128,16,512 --search-seed
    4 --generations 0 --out results/target_search_s3/headline --gains results/tuning/tuned_gains.yaml
  start: results/tuning/tuned_gains.yaml
  lost_budget: paper
  lost_margin: 0
  aim: scenario3
  ceiling: 0.526
  search_seed: 4
  seeds: [128, 16, 512]
  horizon: 50.0
  allowed: {scenario2: 0, scenario3: 143}
  score: 0.32387975009171255
  generation: 0
  search:
    gate: []
    targets: [scenario1 late RMS p99]
    scenario1:
      lost: 0
      paper_lost: 0
      rms: [0.3836, 0.5262]
      chatter: [1.571, 1.337, 1.499]
      sat: [0.0176, 0.0174]
      tilt_p95: 1.05
    scenario2:
      lost: 0
      paper_lost: 0
      rms: [0.9416, 0.9384]
      chatter: [0.747, 0.739, 1.419]
      sat: [0.0, 0.0]
      tilt_p95: 0.982
    scenario3:
      lost: 46
      paper_lost: 143
      rms: [0.8306, 0.87]
      chatter: [1.569, 1.658, 1.126]
      sat: [0.0242, 0.0175]
      tilt_p95: 1.104
