k: [1.8538092374801636, 6.632772445678711, 17.19658088684082, 11.914259910583496, 1.8920867443084717,
  2.6978824138641357]
l: [1.1089799404144287, 22.192832946777344, 2.6659352779388428]
Ld: [4.002185344696045, 6.1361165046691895, 2.1259071826934814, 4.226607799530029, 6.0049028396606445,
  7.412739276885986]
a:
- [1.115092158317566, 1.4302304983139038]
- [21.469409942626953, 10.119826316833496]
- [73.8766860961914, 19.438077926635742]
- [471.01910400390625, 52.33776092529297]
- [1.290720820426941, 1.6431989669799805]
- [34.15513229370117, 7.503452301025391]
eps: 0.3029572069644928
provenance:
  date: '2026-12-16T05:49:21+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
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
  regrow: 1.19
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
  saturation_margin: 0.5
  w_saturation: 10.0
  tune_filters: true
  law: sat
  mode: reverse
  disc_trained: sat
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 58
  loss_start: 2.9715585708618164
  loss_best: 0.6781008243560791
  uncertainty:
    scenario1: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,20.5',
      W6: 'uniform:10,30'}
    scenario2: {m: 'uniform:10%', I: 'uniform:10%', lag_pole: 'uniform:10,40'}
    scenario3: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,20.5',
      W6: 'uniform:10,30', lag_pole: 'uniform:10,40', thrust_max: 'uniform:10%', noise_scale: 'uniform:0.5,2'}
  late_window_s: {scenario1: 10.0, scenario2: 0.0, scenario3: 10.0}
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
    saturation_margin: 0.5
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 1569.8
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
          rms_late_mm: {mean: 4.443274998720881, p50: 4.310322692617774, p95: 6.821190426126122, p99: 8.843109346926212}
          tilt_deg: {p95: 10.20203251838684, max: 16.71085548400879}
          chatter: [0.05979729415048496, 0.12231903429346858, 0.013390150579652982]
          sat_frac: {mean: 0.024899415293475613, max: 0.5237904787063599}
          margin_min: [0.7538561820983887, 2.3457908630371094, 0.9704533815383911]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643457412719727
          tuned:
            chatter: [0.059797294437885284, 0.12231903523206711, 0.013390150852501392]
            sat_frac: 0.02489941567182541
            max_tilt_deg: 16.71085548400879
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
          rms_late_mm: {mean: 4.4667334368568845, p50: 4.324320703744888, p95: 6.892684753984212, p99: 8.885185988619922}
          tilt_deg: {p95: 10.200220918655395, max: 16.710506439208984}
          chatter: [0.059550829228101065, 0.12672312762151705, 0.013556497958234104]
          sat_frac: {mean: 0.024922843447711784, max: 0.5197920799255371}
          margin_min: [0.7536735534667969, 2.5054454803466797, 0.9903618097305298]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604044675827, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642892837524414
          tuned:
            chatter: [0.059550829231739044, 0.12672312557697296, 0.013556498102843761]
            sat_frac: 0.024922844022512436
            max_tilt_deg: 16.710506439208984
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
          rms_late_mm: {mean: 371.5180304716341, p50: 371.48813903331757, p95: 372.381953895092, p99: 372.43492513895035}
          tilt_deg: {p95: 7.005484652519226, max: 7.065709590911865}
          chatter: [0.02726340590743348, 0.02396426186169265, 0.005396144345468201]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0661485195159912, 20.08643341064453, 2.527446985244751]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027792930603, 0.03502587229013443, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259307861328
          tuned:
            chatter: [0.027263406664133072, 0.023964261636137962, 0.005396144464612007]
            sat_frac: 0.0
            max_tilt_deg: 7.065709590911865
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
          rms_late_mm: {mean: 371.5292315464467, p50: 371.4982271194458, p95: 372.3987028002739, p99: 372.4521842598915}
          tilt_deg: {p95: 6.986527013778686, max: 7.048062324523926}
          chatter: [0.026868397166254, 0.02355330396494537, 0.005395277035859181]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0659772157669067, 20.01333999633789, 2.526702404022217]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465361148118973, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009802341461182
          tuned:
            chatter: [0.026868395507335663, 0.023553304374217987, 0.005395276937633753]
            sat_frac: 0.0
            max_tilt_deg: 7.048062324523926
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.65083179215866, p50: 11.345190927386284, p95: 16.748178564012047, p99: 19.448274001479152}
          tilt_deg: {p95: 12.632903909683227, max: 31.89920425415039}
          chatter: [12.683481405651758, 12.734400277415281, 1.3247465655286477]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.2477760314941406, -119.41204833984375, -3.7165136337280273]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 107
          divergence_ci95: [0.17599824632674305, 0.24630487626196607]
          rms_late_mm: {mean: 9.565495998587137, p50: 9.228707291185856, p95: 14.701653458178042, p99: 16.643227934837338}
          tilt_deg: {p95: 12.59816722869873, max: 17.044679641723633}
          chatter: [12.367193551711095, 13.31681092462422, 1.9868413471881254]
          sat_frac: {mean: 0.027909823440383248, max: 0.3622550964355469}
          margin_min: [-2.0055861473083496, -21.146663665771484, -5.275084495544434]
          bounds_hold: 0.07160493827160494
        paired:
          flights: 374
          paper:
            chatter: [12.69773006439209, 12.747621536254883, 1.3266890048980713]
            sat_frac: 0.01757371798157692
            max_tilt_deg: 31.89920425415039
          tuned:
            chatter: [12.226069450378418, 13.215147018432617, 1.9762811660766602]
            sat_frac: 0.02062811143696308
            max_tilt_deg: 17.044679641723633
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742270337226541, p50: 11.338704265654087, p95: 17.116554081439972, p99: 20.873977988958362}
          tilt_deg: {p95: 12.851594924926758, max: 29.08963966369629}
          chatter: [11.80602706282719, 11.899327229194977, 1.3088388207021697]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.883184909820557, -173.72650146484375, -3.5492501258850098]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 133
          divergence_ci95: [0.22367113196759586, 0.299438157149258]
          rms_late_mm: {mean: 9.71913391399863, p50: 9.204992093145847, p95: 14.836111385375254, p99: 19.263205416500565}
          tilt_deg: {p95: 12.750295066833495, max: 69.0990982055664}
          chatter: [11.766452874860537, 12.508002035850586, 1.9865574882338732]
          sat_frac: {mean: 0.02743177121814763, max: 0.3702518939971924}
          margin_min: [-25.55811309814453, -3411.40087890625, -10.447713851928711]
          bounds_hold: 0.11081794195250659
        paired:
          flights: 340
          paper:
            chatter: [11.804633140563965, 11.900345802307129, 1.308584451675415]
            sat_frac: 0.015396193601191044
            max_tilt_deg: 29.08963966369629
          tuned:
            chatter: [11.50584602355957, 12.277544975280762, 1.9501031637191772]
            sat_frac: 0.017617659643292427
            max_tilt_deg: 17.038284301757812
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.71 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.93x, 0.90x, 1.32x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.07 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.82x, 0.68x, 1.88x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 107 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 17.04 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.96x, 1.04x, 1.49x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0206 vs paper 0.0176 + 0.02}
  gate_passed: true
