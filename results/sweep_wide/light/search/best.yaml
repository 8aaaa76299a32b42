k: [2.0718328952789307, 6.0, 15.893465042114256, 11.567718505859377, 1.875775694847107, 2.6268887519836426]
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
provenance:
  date: '2026-12-25T09:07:02+00:00'
  version: 0.1.0
  command: python -m experiments.target_search --gains results/sweep_wide/light/k2_back/gains.yaml --light
    32,64 --generations 16 --out results/sweep_wide/light/search
  start: results/sweep_wide/light/k2_back/gains.yaml
  lost_budget: paper
  lost_margin: 0
  search_seed: 1
  seeds: [48, 16, 96]
  horizon: 50.0
  allowed: {scenario2: 0, scenario3: 36, scenario2 light: 0, scenario3 light: 11}
  score: 0.5725126266479492
  generation: 0
  search:
    gate: []
    targets: [scenario1 late RMS p99]
    scenario1:
      lost: 0
      paper_lost: 0
      rms: [0.4403, 0.5725]
      chatter: [1.107, 0.911, 1.172]
      sat: [0.0692, 0.0691]
      tilt_p95: 0.996
    scenario2:
      lost: 0
      paper_lost: 0
      rms: [0.9498, 0.9469]
      chatter: [0.534, 0.536, 1.334]
      sat: [0.0, 0.0]
      tilt_p95: 0.898
    scenario3:
      lost: 16
      paper_lost: 36
      rms: [0.8382, 0.8143]
      chatter: [1.848, 1.95, 1.201]
      sat: [0.0372, 0.0216]
      tilt_p95: 0.886
    scenario2 light: {lost: 0, paper_lost: 0}
    scenario3 light: {lost: 7, paper_lost: 11}
