k: [1.863920637466482, 7.532516853557915, 16.092941877931548, 10.903295688970559, 1.7393720595133744,
  2.846700238278362]
l: [1.3522287077410844, 26.677312324539237, 2.060310577740163]
Ld: [3.259826591294475, 5.9811660721556645, 1.8366672050167485, 3.6448480152545932, 8.021516692080885,
  3.9357593569688385]
a:
- [0.7979815674152116, 1.3409635355411151]
- [32.190915321792275, 15.0149375553621]
- [110.67924108686016, 25.462499357630087]
- [686.4637579555529, 62.97095454598071]
- [0.9569403222354393, 1.3524325668620532]
- [32.489025434283185, 9.451349459557832]
eps: 0.3622141894167667
lead: [1.018330619873952, 1.423930270206232, 1.5014541534738282, 0.9351377859693685]
cross: 0.8954590290291803
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T16:36:16+00:00'
  version: 0.1.0
  command: python -m experiments.target_search --aim scenario3 --ceiling 0.526 --seeds 128,16,512 --search-seed
    4 --generations 10 --out results/target_search_s3 --gains results/tuning_rho/tuned_gains.yaml --sigma0
    0.03
  start: results/tuning_rho/tuned_gains.yaml
  lost_budget: paper
  lost_margin: 0
  aim: scenario3
  ceiling: 0.526
  search_seed: 4
  seeds: [128, 16, 512]
  horizon: 50.0
  allowed: {scenario2: 0, scenario3: 143}
  score: 0.27972027972027974
  generation: 9
  search:
    gate: []
    targets: [scenario1 late RMS p99]
    scenario1:
      lost: 0
      paper_lost: 0
      rms: [0.3772, 0.5223]
      chatter: [1.684, 1.425, 1.475]
      sat: [0.0177, 0.0174]
      tilt_p95: 1.051
    scenario2:
      lost: 0
      paper_lost: 0
      rms: [0.9601, 0.9568]
      chatter: [0.732, 0.761, 1.378]
      sat: [0.0, 0.0]
      tilt_p95: 0.841
    scenario3:
      lost: 40
      paper_lost: 143
      rms: [0.8388, 0.8926]
      chatter: [1.591, 1.8, 1.096]
      sat: [0.029, 0.0175]
      tilt_p95: 1.132
