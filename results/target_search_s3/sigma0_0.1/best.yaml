k: [2.0718328952789307, 7.844254016876222, 15.893465042114256, 11.567718505859377, 1.875775694847107,
  2.6268887519836426]
l: [1.3318896293640137, 24.135553359985355, 2.0817508697509766]
Ld: [3.395802259445191, 6.326091289520264, 1.8421823978424072, 3.3864026069641113, 7.610668659210205,
  4.0]
a:
- [0.8286855220794678, 1.3145216703414917]
- [31.70528411865234, 13.50100803375244]
- [110.45144653320312, 23.98942184448242]
- [742.3833007812501, 59.577835083007834]
- [0.915393054485321, 1.48079514503479]
- [34.139583587646484, 8.73835277557373]
eps: 0.3661489486694336
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T15:50:03+00:00'
  version: 0.1.0
  command: python -m experiments.target_search --gains results/tuning_rho/tuned_gains.yaml --aim scenario3
    --ceiling 0.526 --seeds 128,16,512 --search-seed 4 --generations 10 --out results/target_search_s3
  start: results/tuning_rho/tuned_gains.yaml
  lost_budget: paper
  lost_margin: 0
  aim: scenario3
  ceiling: 0.526
  search_seed: 4
  seeds: [128, 16, 512]
  horizon: 50.0
  allowed: {scenario2: 0, scenario3: 143}
  score: 0.35664335664335667
  generation: 0
  search:
    gate: []
    targets: []
    scenario1:
      lost: 0
      paper_lost: 0
      rms: [0.3561, 0.4815]
      chatter: [1.74, 1.457, 1.506]
      sat: [0.0176, 0.0174]
      tilt_p95: 1.051
    scenario2:
      lost: 0
      paper_lost: 0
      rms: [0.9506, 0.9473]
      chatter: [0.809, 0.815, 1.343]
      sat: [0.0, 0.0]
      tilt_p95: 0.933
    scenario3:
      lost: 51
      paper_lost: 143
      rms: [0.8238, 0.8725]
      chatter: [1.749, 1.852, 1.147]
      sat: [0.0317, 0.0175]
      tilt_p95: 1.115
