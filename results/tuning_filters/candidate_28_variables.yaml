k: [3.024214506149292, 5.071330547332764, 14.76667594909668, 20.652666091918945, 1.8103947639465332, 3.7305796146392822]
l: [0.829155683517456, 29.328033447265625, 3.9546961784362793]
Ld: [11.011375427246094, 12.706958770751953, 4.3307204246521, 4.776193141937256, 7.603724002838135, 7.752525806427002]
a:
- [1.254530429840088, 1.43206787109375]
- [22.973506927490234, 9.127832412719727]
- [119.52841186523438, 18.483047485351562]
- [774.0401611328125, 27.911195755004883]
- [1.2215921878814697, 1.754289984703064]
- [29.240787506103516, 8.002833366394043]
eps: 0.16474878787994385
provenance:
  date: '2026-12-14T03:44:24+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2]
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
  w_saturation: 10.0
  tune_filters: true
  mode: reverse
  disc_trained: tanh
  validate: 512
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 1.150671362876892
  loss_best: 0.41123121976852417
  uncertainty:
    scenario1: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,20.5',
      W6: 'uniform:10,30'}
    scenario2: {m: 'uniform:10%', I: 'uniform:10%', lag_pole: 'uniform:10,40'}
  late_window_s: {scenario1: 10.0, scenario2: 0.0}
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
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 1447.8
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
          rms_late_mm: {mean: 1.91100229994845, p50: 1.841690973378718, p95: 3.2231020508334036, p99: 4.34610154479742}
          tilt_deg: {p95: 10.237711906433105, max: 17.115690231323242}
          chatter: [0.10817641305766301, 0.15412785547960084, 0.01266870383915375]
          sat_frac: {mean: 0.024683095562068047, max: 0.5409836173057556}
          margin_min: [0.5574027895927429, 7.677240371704102, 2.085223913192749]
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
          rms_late_mm: {mean: 1.9183379955620694, p50: 1.8477424746379256, p95: 3.2410137238912284, p99: 4.361366177909074}
          tilt_deg: {p95: 10.235233116149901, max: 17.116619110107422}
          chatter: [0.10773354251432465, 0.15476272274099756, 0.012715002387267305]
          sat_frac: {mean: 0.024690904932867852, max: 0.5409836173057556}
          margin_min: [0.5587369203567505, 7.763952255249023, 2.101418972015381]
          bounds_hold: 1.0
    scenario2:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.5786074330099, p50: 413.4765863418579, p95: 415.65907150506973, p99: 415.78921884298325}
          tilt_deg: {p95: 5.939657664299011, max: 6.021259307861328}
          chatter: [0.03332027603028109, 0.035025873436097754, 0.002870909858302184]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9488711357116699, 18.111736297607422, 1.9476560354232788]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 358.9984465506859, p50: 358.9906245470047, p95: 359.3153789639473, p99: 359.33362156152725}
          tilt_deg: {p95: 8.374272108078003, max: 8.817278861999512}
          chatter: [0.034020952341961674, 0.04219474933415768, 0.005409689691077801]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.7981717586517334, 19.81930160522461, 3.677356243133545]
          bounds_hold: 1.0
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.5824053664692, p50: 413.4793430566788, p95: 415.6844660639763, p99: 415.8116805553436}
          tilt_deg: {p95: 5.927851462364197, max: 6.009802341461182}
          chatter: [0.03294038127569365, 0.034653609545785, 0.0028660080683948763]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9493162035942078, 18.112516403198242, 1.9484037160873413]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 359.01337407995015, p50: 359.00481045246124, p95: 359.33384001255035, p99: 359.35303568840027}
          tilt_deg: {p95: 8.398037958145142, max: 8.8134765625}
          chatter: [0.03363451263430761, 0.041927389487682376, 0.005383858923778462]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.7983943819999695, 18.590715408325195, 3.6796016693115234]
          bounds_hold: 1.0
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 17.12 deg, limit 25'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.68x, 1.13x, 1.25x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 8.82 deg, limit 25'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 1.02x, 1.20x, 1.88x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
  gate_passed: true
