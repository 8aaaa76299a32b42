k: [2.15006363773324, 8.295396743078824, 15.481419071050205, 11.454460774283408, 1.8703699833723533, 2.6036418257128404]
l: [1.4157387189115223, 24.82020960863812, 1.9169986430529775]
Ld: [3.214825973343681, 6.39071426488189, 1.7562866483002055, 3.145242608642544, 8.23622966564389, 8.661432064462401]
a:
- [0.7506129999905043, 1.2780709666656787]
- [24.871838874504142, 12.33578649905045]
- [87.00254593995115, 21.357227310967144]
- [595.1554712731983, 51.63103163802125]
- [0.8163305500013801, 1.4303093184178293]
- [34.13440061803423, 9.193603041634223]
eps: 0.39001679708386006
lead: 1.1591165970361457
cross: 1.0051380600408206
provenance:
  date: '2026-12-24T00:38:25+00:00'
  version: 0.1.0
  command: python -m experiments.target_search --gains results/target_search_192/best.yaml --lost-margin
    4 --seeds 48,16,192 --search-seed 3 --generations 10 --out results/target_search_margin
  start: results/target_search_192/best.yaml
  lost_budget: paper
  lost_margin: 4
  search_seed: 3
  seeds: [48, 16, 192]
  horizon: 50.0
  allowed: {scenario2: 0, scenario3: 60}
  score: 0.566748321056366
  generation: 9
  search:
    gate: []
    targets: [scenario1 late RMS mean, scenario1 late RMS p99]
    scenario1:
      lost: 0
      paper_lost: 0
      rms: [0.5379, 0.5667]
      chatter: [1.224, 1.046, 1.193]
      sat: [0.0293, 0.0297]
      tilt_p95: 1.008
    scenario2:
      lost: 0
      paper_lost: 0
      rms: [0.9784, 0.9756]
      chatter: [0.854, 0.842, 1.134]
      sat: [0.0, 0.0]
      tilt_p95: 0.833
    scenario3:
      lost: 54
      paper_lost: 64
      rms: [0.9019, 0.9778]
      chatter: [1.207, 1.271, 1.484]
      sat: [0.0247, 0.0156]
      tilt_p95: 1.051
