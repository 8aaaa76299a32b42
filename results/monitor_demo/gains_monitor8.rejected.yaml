k: [1.616696834564209, 6.1039137840271, 16.320621490478516, 24.791501998901367, 1.557046890258789, 3.0630970001220703]
l: [1.0181477069854736, 24.45828628540039, 3.1094937324523926]
Ld: [6.345087051391602, 6.371302127838135, 3.0184550285339355, 2.4535470008850098, 6.186111927032471,
  6.188421249389648]
a:
- [0.9803493022918701, 1.9104597568511963]
- [33.88218688964844, 6.4655046463012695]
- [92.14039611816406, 15.605340003967285]
- [579.8763427734375, 27.462034225463867]
- [1.1204169988632202, 1.950718879699707]
- [38.43595886230469, 6.53580379486084]
eps: 0.19569940865039825
lead: 1.0
provenance:
  date: '2026-12-22T06:22:35+00:00'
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
  monitor: 8
  validate: 128
  gate_scenario: []
  train_flights: [1073741824, 1073741828]
  validation_flights: [0, 128]
  steps: 42
  best_step: 26
  loss_start: 1.278777003288269
  loss_best: 0.10661285370588303
  monitor_flights: [1610612736, 1610612744]
  monitor_loss_start: 1.5212639570236206
  monitor_loss_best: 0.16363096237182617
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
  wall_s: 225.0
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
          rms_late_mm: {mean: 2.665454020643665, p50: 2.6427805423736572, p95: 4.044166975654662, p99: 4.29956038016826}
          tilt_deg: {p95: 11.227015876770016, max: 12.22283935546875}
          chatter: [0.13356452411971986, 0.1766779245226644, 0.012246145681274356]
          sat_frac: {mean: 0.04839272294520924, max: 0.5911362767219543}
          margin_min: [0.7142807841300964, 2.2035579681396484, 1.298526644706726]
          bounds_hold: 1.0
        paired:
          flights: 128
          paper:
            chatter: [0.06655722856521606, 0.13055840134620667, 0.00917763076722622]
            sat_frac: 0.047715865075588226
            max_tilt_deg: 12.279536247253418
          tuned:
            chatter: [0.1335645169019699, 0.17667792737483978, 0.01224614679813385]
            sat_frac: 0.04839272052049637
            max_tilt_deg: 12.22283935546875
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
          rms_late_mm: {mean: 2.6811033276317175, p50: 2.649407950229943, p95: 4.066178924404085, p99: 4.313627150841058}
          tilt_deg: {p95: 11.221548271179197, max: 12.218904495239258}
          chatter: [0.1316246131900698, 0.17815122054889798, 0.012338878637820017]
          sat_frac: {mean: 0.04833545111796411, max: 0.5884705185890198}
          margin_min: [0.714421272277832, 2.277345657348633, 1.3178520202636719]
          bounds_hold: 1.0
        paired:
          flights: 128
          paper:
            chatter: [0.06651313602924347, 0.13497772812843323, 0.009311506524682045]
            sat_frac: 0.04757268726825714
            max_tilt_deg: 12.279572486877441
          tuned:
            chatter: [0.13162462413311005, 0.1781512200832367, 0.012338878586888313]
            sat_frac: 0.048335447907447815
            max_tilt_deg: 12.218904495239258
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 128}
    'scenario1: tilt': {passed: true, detail: 'max 12.22 deg, limit 25 (the larger of 25 and the paper''s
        12.28)'}
    'scenario1: chattering': {passed: false, detail: 'U2..U4 2.01x, 1.35x, 1.33x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
  gate_passed: false
