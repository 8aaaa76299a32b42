k: [1.133923888206482, 6.248929977416992, 14.4719820022583, 20.798097610473633, 1.1306812763214111, 2.2606189250946045]
l: [1.0414392948150635, 20.77509880065918, 2.2617850303649902]
Ld: [4.526268005371094, 4.512909889221191, 4.067132472991943, 3.5749847888946533, 4.522834777832031, 4.522670745849609]
a:
- [1.0, 2.0]
- [25.0, 10.0]
- [64.0, 16.0]
- [400.0, 40.0]
- [1.0, 2.0]
- [25.0, 10.0]
eps: 0.26697295904159546
provenance:
  date: '2026-12-13T21:50:47+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2]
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
  loss_start: 1.1502368450164795
  loss_best: 0.838675856590271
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
    safety: 0.1
    max_tilt: 0.4363323129985824
    w_tilt: 10.0
    max_chatter: 2.0
    w_chatter: 10.0
    max_saturation: 0.02
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.05}
  wall_s: 413.6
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
          rms_late_mm: {mean: 6.741721693288127, p50: 6.540436064824462, p95: 10.2022023871541, p99: 11.590705113485452}
          tilt_deg: {p95: 10.280195093154907, max: 16.620521545410156}
          chatter: [0.0947853192265029, 0.15495543076394824, 0.01028329749351542]
          sat_frac: {mean: 0.024973604187835008, max: 0.5261895060539246}
          margin_min: [0.6754792928695679, 0.9322795867919922, 0.44351518154144287]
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
          rms_late_mm: {mean: 6.809039459767519, p50: 6.590712815523148, p95: 10.428387904539704, p99: 11.713822502642868}
          tilt_deg: {p95: 10.278052520751952, max: 16.61946678161621}
          chatter: [0.09251330119150225, 0.15674841443978949, 0.010385193132606219]
          sat_frac: {mean: 0.024957204615930095, max: 0.5217912793159485}
          margin_min: [0.6745086908340454, 1.05108642578125, 0.46440112590789795]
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
          rms_late_mm: {mean: 411.63031867472455, p50: 411.5646779537201, p95: 413.07330429553986, p99: 413.1643983721733}
          tilt_deg: {p95: 6.27882399559021, max: 6.3544535636901855}
          chatter: [0.06546820816220134, 0.0678491547369049, 0.003261986083998636]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9816010594367981, 19.31377601623535, 2.1765499114990234]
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
          rms_late_mm: {mean: 411.63130360655487, p50: 411.5647226572037, p95: 413.0919933319092, p99: 413.1806868314743}
          tilt_deg: {p95: 6.260206246376038, max: 6.336258888244629}
          chatter: [0.06277783967016148, 0.06582638097097515, 0.0032236585034297605]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9823741316795349, 19.311113357543945, 2.175875663757324]
          bounds_hold: 1.0
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.62 deg, limit 25'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.47x, 1.14x, 1.02x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 6.35 deg, limit 25'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 1.96x, 1.94x, 1.14x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
  gate_passed: true
