k: [1.5662477016448975, 5.955653667449951, 16.120380401611328, 25.533527374267578, 1.4817436933517456,
  2.959991693496704]
l: [0.9924668073654175, 23.410884857177734, 2.9889419078826904]
Ld: [6.0304765701293945, 5.970530033111572, 3.387094497680664, 4.509353160858154, 5.956808090209961, 5.960443496704102]
a:
- [1.0, 2.0]
- [25.0, 10.0]
- [64.0, 16.0]
- [400.0, 40.0]
- [1.0, 2.0]
- [25.0, 10.0]
eps: 0.21203075349330902
provenance:
  date: '2026-12-14T04:24:50+00:00'
  version: 0.1.0
  scenario: [scenario1]
  spec: /work/main/tuning/default_uncertainty.yaml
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
  w_saturation: 10.0
  tune_filters: false
  mode: reverse
  disc_trained: tanh
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 20
  best_step: 19
  loss_start: 1.3011692762374878
  loss_best: 0.26730501651763916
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
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 205.1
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
          rms_late_mm: {mean: 4.048832886610398, p50: 3.9378295186907053, p95: 6.272381916642188, p99: 8.23714654892683}
          tilt_deg: {p95: 10.357378435134887, max: 16.747554779052734}
          chatter: [0.0975312196824234, 0.1534392390094581, 0.010713211178881465]
          sat_frac: {mean: 0.024868177702956018, max: 0.5273890495300293}
          margin_min: [0.6472322940826416, 3.1610069274902344, 1.1539585590362549]
          bounds_hold: 1.0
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
          rms_late_mm: {mean: 4.066170284204418, p50: 3.945128060877323, p95: 6.310071912594139, p99: 8.28077606856823}
          tilt_deg: {p95: 10.35557460784912, max: 16.745594024658203}
          chatter: [0.09377702021447476, 0.1528589008594281, 0.010797229268973751]
          sat_frac: {mean: 0.024879891810996924, max: 0.5249900221824646}
          margin_min: [0.6450977325439453, 3.2897777557373047, 1.1700536012649536]
          bounds_hold: 1.0
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.75 deg, limit 25'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.51x, 1.13x, 1.06x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
  gate_passed: true
