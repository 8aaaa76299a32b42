k: [1.7048723741749312, 7.888653211533338, 18.023356876325213, 11.607281797787374, 1.7334205227173425,
  2.922232656676396]
l: [1.3387639344893931, 27.198267232172423, 2.4996908376774543]
Ld: [3.663408250091783, 7.0600018645589975, 1.5923677556106346, 3.61300608439105, 6.406137098211689, 7.61782605218479]
a:
- [1.088754276252221, 1.155341998921987]
- [22.17249543593648, 12.000268948708346]
- [71.44731916839149, 21.90417638342735]
- [497.6145167668517, 59.21413526429158]
- [1.0498654687506737, 1.4013607884984254]
- [38.29035578805998, 8.059987471797154]
eps: 0.31268118018479035
lead: 1.0528443473243625
cross: 0.8720483023805968
provenance:
  date: '2026-12-23T23:09:43+00:00'
  version: 0.1.0
  command: python -m experiments.target_search --gains results/target_search_192/best.yaml --lost-budget
    results/tuning/tuned_gains.yaml --lost-margin 3 --seeds 48,16,384 --search-seed 2 --generations 10
    --out results/target_search_384
  start: results/target_search_192/best.yaml
  lost_budget: results/tuning/tuned_gains.yaml
  lost_margin: 3
  search_seed: 2
  seeds: [48, 16, 384]
  horizon: 50.0
  allowed: {scenario2: 0, scenario3: 83}
  score: 0.7774268984794617
  generation: 4
  search:
    gate: []
    targets: [scenario1 late RMS mean, scenario1 late RMS p99]
    scenario1:
      lost: 0
      paper_lost: 0
      rms: [0.6314, 0.7774]
      chatter: [1.16, 0.975, 1.395]
      sat: [0.0435, 0.0436]
      tilt_p95: 1.059
    scenario2:
      lost: 0
      paper_lost: 0
      rms: [0.9285, 0.9257]
      chatter: [1.345, 1.261, 1.806]
      sat: [0.0, 0.0]
      tilt_p95: 1.159
    scenario3:
      lost: 65
      paper_lost: 112
      rms: [1.0034, 1.2494]
      chatter: [1.061, 1.151, 1.539]
      sat: [0.0201, 0.0181]
      tilt_p95: 1.107
