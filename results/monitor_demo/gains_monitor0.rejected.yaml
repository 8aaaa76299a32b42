k: [1.7867432832717896, 6.0427093505859375, 16.360698699951172, 24.928375244140625, 1.6809568405151367,
  3.261669397354126]
l: [1.0082132816314697, 24.159088134765625, 3.358506441116333]
Ld: [6.992684364318848, 7.078885555267334, 2.8547258377075195, 2.1267964839935303, 6.646660804748535,
  6.653900623321533]
a:
- [0.9276650547981262, 1.8077298402786255]
- [31.25389862060547, 6.340273380279541]
- [98.86602783203125, 15.79636287689209]
- [621.3629150390625, 25.92792510986328]
- [1.1567802429199219, 1.9917597770690918]
- [41.09998321533203, 6.150838375091553]
eps: 0.18244460225105286
lead: 1.0
provenance:
  date: '2026-12-22T06:18:03+00:00'
  version: 0.1.0
  scenario: [scenario1]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: paper
  airframe: null
  seeds: 4
  seed: 0
  horizon: 30.0
  settle: 10.0
  dt: 0.001
  lr: 0.05
  optimizer: adam
  clip: 1.0
  regrow: 1.0
  objective: mean+cvar
  alpha: 0.25
  w_u: 0.0
  w_psi: 1.0
  w_bound: 10.0
  safety: 0.25
  max_tilt: 25.0
  w_tilt: 10.0
  max_chatter: 2.0
  chatter_margin: 0.0
  w_chatter: 10.0
  max_saturation: 0.02
  saturation_margin: 0.0
  w_saturation: 10.0
  tune_filters: true
  tune_lead: false
  law: tanh
  mode: reverse
  monitor: 0
  validate: 128
  gate_scenario: []
  train_flights: [1073741824, 1073741828]
  validation_flights: [0, 128]
  steps: 42
  best_step: 41
  loss_start: 1.278777003288269
  loss_best: 0.07469166070222855
  monitor_flights: [1610612736, 1610612736]
  monitor_loss_start: null
  monitor_loss_best: null
  uncertainty:
    scenario1: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,24',
      W6: 'uniform:10,30'}
  late_window_s: {scenario1: 10.0}
  cost:
    w_psi: 1.0
    w_u: 0.0
    cap: 10.0
    objective: mean+cvar
    alpha: 0.25
    w_bound: 10.0
    safety: 0.25
    max_tilt: 0.4363323129985824
    w_tilt: 10.0
    max_chatter: 2.0
    chatter_margin: 0.0
    w_chatter: 10.0
    max_saturation: 0.02
    saturation_margin: 0.0
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 160.1
  validation:
    scenario1:
      sat:
        paper:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 8.464556580292992, p50: 8.2441340200603, p95: 12.338608596473932, p99: 13.551378808915617}
          tilt_deg: {p95: 10.926960563659666, max: 12.279536247253418}
          chatter: [0.06655722137656994, 0.1305583922949154, 0.009177631200145697]
          sat_frac: {mean: 0.0477158653029619, max: 0.5724758505821228}
          margin_min: [0.6286948919296265, 1.7605667114257812, 0.21246027946472168]
          bounds_hold: 1.0
        tuned:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 2.2598317027586745, p50: 2.1929782815277576, p95: 3.427540196571498, p99: 3.735572607256472}
          tilt_deg: {p95: 11.248064327239987, max: 12.09288501739502}
          chatter: [0.13774769322481006, 0.18204898032126948, 0.013011549559450941]
          sat_frac: {mean: 0.04822611202689586, max: 0.5911362767219543}
          margin_min: [0.7235615253448486, 0.9636154174804688, 1.5484856367111206]
          bounds_hold: 1.0
        paired:
          flights: 128
          paper:
            chatter: [0.06655722856521606, 0.13055840134620667, 0.00917763076722622]
            sat_frac: 0.047715865075588226
            max_tilt_deg: 12.279536247253418
          tuned:
            chatter: [0.13774770498275757, 0.1820489764213562, 0.013011549599468708]
            sat_frac: 0.04822611063718796
            max_tilt_deg: 12.09288501739502
      tanh:
        paper:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 8.566401182179106, p50: 8.345048874616623, p95: 12.613200582563877, p99: 13.932784385979176}
          tilt_deg: {p95: 10.926442050933836, max: 12.279572486877441}
          chatter: [0.06651313451584429, 0.1349777215218637, 0.009311506226367783]
          sat_frac: {mean: 0.047572683901307755, max: 0.5684771537780762}
          margin_min: [0.6295272707939148, 1.8744163513183594, 0.2292100191116333]
          bounds_hold: 1.0
        tuned:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 2.271654605465301, p50: 2.2171660093590617, p95: 3.4631919697858384, p99: 3.745603410061449}
          tilt_deg: {p95: 11.24432473182678, max: 12.090287208557129}
          chatter: [0.13636373018380255, 0.1844798240927048, 0.01314571954208077]
          sat_frac: {mean: 0.048153219321648066, max: 0.5884705185890198}
          margin_min: [0.723609983921051, 1.0123329162597656, 1.569698691368103]
          bounds_hold: 1.0
        paired:
          flights: 128
          paper:
            chatter: [0.06651313602924347, 0.13497772812843323, 0.009311506524682045]
            sat_frac: 0.04757268726825714
            max_tilt_deg: 12.279572486877441
          tuned:
            chatter: [0.13636372983455658, 0.18447983264923096, 0.013145718723535538]
            sat_frac: 0.04815322160720825
            max_tilt_deg: 12.090287208557129
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 128}
    'scenario1: tilt': {passed: true, detail: 'max 12.09 deg, limit 25 (the larger of 25 and the paper''s
        12.28)'}
    'scenario1: chattering': {passed: false, detail: 'U2..U4 2.07x, 1.39x, 1.42x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
  gate_passed: false
