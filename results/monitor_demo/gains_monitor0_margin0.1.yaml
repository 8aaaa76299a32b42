k: [1.8521482944488525, 6.013703346252441, 15.957286834716797, 29.13089942932129, 1.7346702814102173,
  3.3625950813293457]
l: [1.0083080530166626, 28.431514739990234, 3.470612049102783]
Ld: [6.837416648864746, 7.182811737060547, 2.844189167022705, 2.151986837387085, 6.860435962677002, 6.869610786437988]
a:
- [0.8599478006362915, 1.7351173162460327]
- [26.4180850982666, 6.07735013961792]
- [92.7896728515625, 15.73837661743164]
- [566.6304931640625, 28.04897117614746]
- [1.1670926809310913, 1.8456660509109497]
- [42.353782653808594, 5.992780685424805]
eps: 0.18900910019874573
lead: 1.0
provenance:
  date: '2026-12-22T07:04:00+00:00'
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
  chatter_margin: 0.1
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
  loss_best: 0.07678422331809998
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
    chatter_margin: 0.1
    w_chatter: 10.0
    max_saturation: 0.02
    saturation_margin: 0.0
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 230.8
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
          rms_late_mm: {mean: 2.3268800641744747, p50: 2.24734703078866, p95: 3.5463283071294427, p99: 3.9756880234926943}
          tilt_deg: {p95: 11.268439483642574, max: 12.104527473449707}
          chatter: [0.1173503753670957, 0.15709610341582447, 0.013263893877592636]
          sat_frac: {mean: 0.04839792954771838, max: 0.591802716255188}
          margin_min: [0.721386194229126, 5.320493698120117, 1.6558191776275635]
          bounds_hold: 1.0
        paired:
          flights: 128
          paper:
            chatter: [0.06655722856521606, 0.13055840134620667, 0.00917763076722622]
            sat_frac: 0.047715865075588226
            max_tilt_deg: 12.279536247253418
          tuned:
            chatter: [0.11735037714242935, 0.15709610283374786, 0.013263894245028496]
            sat_frac: 0.04839793220162392
            max_tilt_deg: 12.104527473449707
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
          rms_late_mm: {mean: 2.336503747756069, p50: 2.2551867878064513, p95: 3.5623558331280947, p99: 3.989068777300418}
          tilt_deg: {p95: 11.264318895339962, max: 12.103072166442871}
          chatter: [0.11637581390095875, 0.1580481406999752, 0.013336991596588632]
          sat_frac: {mean: 0.04836408682058391, max: 0.5911362767219543}
          margin_min: [0.7214130163192749, 5.380990982055664, 1.669046401977539]
          bounds_hold: 1.0
        paired:
          flights: 128
          paper:
            chatter: [0.06651313602924347, 0.13497772812843323, 0.009311506524682045]
            sat_frac: 0.04757268726825714
            max_tilt_deg: 12.279572486877441
          tuned:
            chatter: [0.11637581139802933, 0.1580481231212616, 0.013336991891264915]
            sat_frac: 0.04836408793926239
            max_tilt_deg: 12.103072166442871
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 128}
    'scenario1: tilt': {passed: true, detail: 'max 12.10 deg, limit 25 (the larger of 25 and the paper''s
        12.28)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.76x, 1.20x, 1.45x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
  gate_passed: true
