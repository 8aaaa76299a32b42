k: [1.5670207738876343, 5.954870223999023, 16.121932983398438, 30.856494903564453, 1.4823962450027466,
  2.960991859436035]
l: [0.9923484921455383, 30.943634033203125, 2.9901859760284424]
Ld: [6.033051013946533, 5.975165843963623, 3.4005424976348877, 2.8950490951538086, 5.95946741104126, 5.962980270385742]
a:
- [1.0, 2.0]
- [25.0, 10.0]
- [64.0, 16.0]
- [400.0, 40.0]
- [1.0, 2.0]
- [25.0, 10.0]
eps: 0.21191608905792236
provenance:
  date: '2026-12-13T22:06:31+00:00'
  version: 0.1.0
  scenario: [scenario1]
  spec: /work/main/tuning/default_uncertainty.yaml
  vary: []
  init: paper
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
  safety: 0.1
  max_tilt: 25.0
  w_tilt: 10.0
  max_chatter: 2.0
  w_chatter: 10.0
  max_saturation: 0.02
  w_saturation: 10.0
  tune_filters: false
  mode: reverse
  disc_trained: tanh
  validate: 512
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 20
  best_step: 19
  loss_start: 1.3003009557724
  loss_best: 0.26690155267715454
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
    safety: 0.1
    max_tilt: 0.4363323129985824
    w_tilt: 10.0
    max_chatter: 2.0
    w_chatter: 10.0
    max_saturation: 0.02
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 463.9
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
          rms_late_mm: {mean: 4.042430756271642, p50: 3.9322441443800926, p95: 6.265273387543855, p99: 8.229834651574492}
          tilt_deg: {p95: 10.359385967254637, max: 16.74894142150879}
          chatter: [0.09752478114387486, 0.14680714420683216, 0.01048193859969615]
          sat_frac: {mean: 0.0248494351762929, max: 0.5365853905677795}
          margin_min: [0.6496087312698364, 8.794265747070312, 1.1382619142532349]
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
          rms_late_mm: {mean: 4.059113317225638, p50: 3.937291447073221, p95: 6.302028615027665, p99: 8.27256767079234}
          tilt_deg: {p95: 10.357663011550903, max: 16.746780395507812}
          chatter: [0.09373992763721617, 0.14512157332501374, 0.010518737572056125]
          sat_frac: {mean: 0.02484240687408601, max: 0.5337864756584167}
          margin_min: [0.6475329399108887, 8.88545036315918, 1.1492575407028198]
          bounds_hold: 1.0
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.75 deg, limit 25'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.51x, 1.08x, 1.04x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
  gate_passed: true
