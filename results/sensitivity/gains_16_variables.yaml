k: [1.4623061418533325, 6.029117584228516, 15.559703826904297, 17.64475440979004, 1.3348102569580078,
  2.644331932067871]
l: [1.0036355257034302, 21.446460723876953, 2.674865484237671]
Ld: [5.58966064453125, 5.80741548538208, 3.9125096797943115, 4.039285182952881, 5.326549530029297, 5.332146167755127]
a:
- [1.0, 2.0]
- [25.0, 10.0]
- [64.0, 16.0]
- [400.0, 40.0]
- [1.0, 2.0]
- [25.0, 10.0]
eps: 0.2284652441740036
provenance:
  date: '2026-12-14T01:03:54+00:00'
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
  w_chatter: 10.0
  max_saturation: 0.02
  w_saturation: 10.0
  tune_filters: false
  mode: reverse
  disc_trained: tanh
  validate: 512
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 1.1506710052490234
  loss_best: 0.6644831895828247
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
    w_chatter: 10.0
    max_saturation: 0.02
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 1127.9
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
          rms_late_mm: {mean: 4.752978807573527, p50: 4.639389226213098, p95: 7.198848784901201, p99: 9.026471897959707}
          tilt_deg: {p95: 10.343378400802612, max: 16.703670501708984}
          chatter: [0.0920663411161513, 0.1528922772995429, 0.010645238642609911]
          sat_frac: {mean: 0.024853339873516234, max: 0.5241903066635132}
          margin_min: [0.6594201326370239, 1.2645988464355469, 0.8485609292984009]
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
          rms_late_mm: {mean: 4.7880562347017985, p50: 4.672162001952529, p95: 7.245347299613058, p99: 9.079895624890922}
          tilt_deg: {p95: 10.341844177246093, max: 16.701988220214844}
          chatter: [0.08950214937794954, 0.1552089633551077, 0.0108142361168575]
          sat_frac: {mean: 0.02486114930070471, max: 0.5213914513587952}
          margin_min: [0.658200740814209, 1.4316482543945312, 0.8732657432556152]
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
          rms_late_mm: {mean: 408.29370031133294, p50: 408.2539975643158, p95: 409.1606482863426, p99: 409.2181146144867}
          tilt_deg: {p95: 6.555958366394043, max: 6.618950366973877}
          chatter: [0.06550999730825424, 0.0676463750169205, 0.003467607962193142]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9478417038917542, 19.67605972290039, 2.5821969509124756]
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
          rms_late_mm: {mean: 408.293362299446, p50: 408.2537889480591, p95: 409.1724470257759, p99: 409.2271277308464}
          tilt_deg: {p95: 6.524136042594909, max: 6.587576866149902}
          chatter: [0.06174349983848515, 0.06472078080332722, 0.0034053541157845757]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9488396644592285, 19.780075073242188, 2.5845189094543457]
          bounds_hold: 1.0
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.70 deg, limit 25'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.43x, 1.12x, 1.05x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 6.62 deg, limit 25'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 1.97x, 1.93x, 1.21x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
  gate_passed: true
