k: [1.5662469863891602, 5.955655097961426, 16.120376586914062, 25.53363037109375, 1.4817432165145874,
  2.959991455078125]
l: [0.9924668073654175, 23.410907745361328, 2.9889400005340576]
Ld: [6.030472755432129, 5.970523357391357, 3.387101411819458, 4.509357929229736, 5.956805229187012, 5.960440635681152]
a:
- [1.0, 2.0]
- [25.0, 10.0]
- [64.0, 16.0]
- [400.0, 40.0]
- [1.0, 2.0]
- [25.0, 10.0]
eps: 0.212030827999115
provenance:
  date: '2026-12-16T15:08:41+00:00'
  version: 0.1.0
  scenario: [scenario1]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: paper
  airframe: null
  seeds: 8
  seed: 0
  horizon: 25.0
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
  tune_filters: false
  law: tanh
  mode: reverse
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 20
  best_step: 19
  loss_start: 1.3011692762374878
  loss_best: 0.2673056125640869
  uncertainty:
    scenario1: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,20.5',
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
  wall_s: 174.2
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.047008622019348, p50: 8.67050839588046, p95: 14.004040043801067, p99: 15.24238740094006}
          tilt_deg: {p95: 10.176101636886596, max: 16.643457412719727}
          chatter: [0.06446881653027958, 0.1363045202451758, 0.010110765128047206]
          sat_frac: {mean: 0.024914252828239114, max: 0.5197920799255371}
          margin_min: [0.6013333797454834, 1.1752815246582031, 0.18298077583312988]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 4.048837975233255, p50: 3.9378299843519926, p95: 6.272388552315532, p99: 8.237147787585855}
          tilt_deg: {p95: 10.35737109184265, max: 16.747554779052734}
          chatter: [0.09753129344608169, 0.15343922988540726, 0.010713209704590554]
          sat_frac: {mean: 0.024868177702956018, max: 0.5273890495300293}
          margin_min: [0.6472318172454834, 3.161039352416992, 1.1539568901062012]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643457412719727
          tuned:
            chatter: [0.0975312888622284, 0.1534392237663269, 0.01071320939809084]
            sat_frac: 0.024868177250027657
            max_tilt_deg: 16.747554779052734
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.156713174434117, p50: 8.736764080822468, p95: 14.302077703177929, p99: 15.706766955554484}
          tilt_deg: {p95: 10.174847602844237, max: 16.642892837524414}
          chatter: [0.06432604051224189, 0.14098466108407592, 0.010251577523376909]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011759042739868, 1.3140945434570312, 0.2002582550048828]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 4.066173651153804, p50: 3.9451264310628176, p95: 6.310070422478019, p99: 8.280754406005144}
          tilt_deg: {p95: 10.355573272705078, max: 16.745594024658203}
          chatter: [0.09377707631938392, 0.15285887168283807, 0.010797225525493559]
          sat_frac: {mean: 0.024879891810996924, max: 0.5249900221824646}
          margin_min: [0.6450972557067871, 3.2898082733154297, 1.1700516939163208]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604044675827, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642892837524414
          tuned:
            chatter: [0.09377707540988922, 0.1528588831424713, 0.010797225870192051]
            sat_frac: 0.02487989142537117
            max_tilt_deg: 16.745594024658203
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.75 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.51x, 1.13x, 1.06x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
  gate_passed: true
