k: [1.8445013761520386, 6.261283874511719, 12.162359237670898, 15.801055908203125, 1.7536499500274658,
  2.7486937046051025]
l: [1.0162551403045654, 21.3189697265625, 2.7724313735961914]
Ld: [3.856212854385376, 5.3371806144714355, 2.3189823627471924, 4.031618595123291, 5.921424865722656,
  6.846038341522217]
a:
- [1.080748438835144, 1.4021377563476562]
- [19.70664405822754, 9.893655776977539]
- [70.60692596435547, 18.84054183959961]
- [487.8196105957031, 49.64169692993164]
- [1.3063223361968994, 1.6660364866256714]
- [34.033267974853516, 7.243557453155518]
eps: 0.26689770817756653
provenance:
  date: '2026-12-14T07:05:36+00:00'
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
  saturation_margin: 0.5
  max_saturation: 0.02
  w_saturation: 10.0
  tune_filters: true
  mode: reverse
  disc_trained: tanh
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 3.1623923778533936
  loss_best: 0.6966153979301453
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
  wall_s: 0.0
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
          rms_late_mm: {mean: 4.280322024669658, p50: 4.1799352038651705, p95: 6.559603963978589, p99: 8.618851853534578}
          tilt_deg: {p95: 10.14241771697998, max: 16.623872756958008}
          chatter: [0.06509259348604246, 0.11944779066107003, 0.013127538826665841]
          sat_frac: {mean: 0.024986099457237287, max: 0.5277888774871826}
          margin_min: [0.6454755067825317, 1.1520748138427734, 1.0353789329528809]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643457412719727
          tuned:
            chatter: [0.06509259343147278, 0.11944779008626938, 0.013127539306879044]
            sat_frac: 0.02498609945178032
            max_tilt_deg: 16.623872756958008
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
          rms_late_mm: {mean: 4.306080237483911, p50: 4.18540951795876, p95: 6.613760464824736, p99: 8.659062050282955}
          tilt_deg: {p95: 10.144791650772094, max: 16.62446403503418}
          chatter: [0.0643315505112696, 0.12203718478122028, 0.013261564293316042]
          sat_frac: {mean: 0.024980632742881426, max: 0.5249900221824646}
          margin_min: [0.6449668407440186, 1.3133258819580078, 1.0579111576080322]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604044675827, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642892837524414
          tuned:
            chatter: [0.0643315538764, 0.12203718721866608, 0.013261564075946808]
            sat_frac: 0.024980632588267326
            max_tilt_deg: 16.62446403503418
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
          rms_late_mm: {mean: 374.5939315413125, p50: 374.5644688606262, p95: 375.40660351514816, p99: 375.454683303833}
          tilt_deg: {p95: 6.880285859107971, max: 6.921432018280029}
          chatter: [0.0306296231901797, 0.027034641168938833, 0.00536014086992509]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9680579900741577, 20.18405532836914, 2.6238670349121094]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027792930603, 0.03502587229013443, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259307861328
          tuned:
            chatter: [0.03062962368130684, 0.027034640312194824, 0.005360140930861235]
            sat_frac: 0.0
            max_tilt_deg: 6.921432018280029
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
          rms_late_mm: {mean: 374.60934632690623, p50: 374.5794743299484, p95: 375.4286125302315, p99: 375.4790332913399}
          tilt_deg: {p95: 6.85745792388916, max: 6.900047779083252}
          chatter: [0.029618875469168415, 0.025940100002117106, 0.005342588179701124]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9686627984046936, 20.210308074951172, 2.629138708114624]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465361148118973, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009802341461182
          tuned:
            chatter: [0.029618874192237854, 0.025940099731087685, 0.005342588294297457]
            sat_frac: 0.0
            max_tilt_deg: 6.900047779083252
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
          diverged: 85
          divergence_ci95: [0.1362963882209846, 0.20070920884390975]
          rms_late_mm: {mean: 9.909546847370141, p50: 9.44533571600914, p95: 15.575309842824936, p99: 18.19161765277386}
          tilt_deg: {p95: 13.178184413909912, max: 58.56123733520508}
          chatter: [15.406010694749462, 16.363475827478414, 2.126766930000564]
          sat_frac: {mean: 0.03693323596587854, max: 0.3646541237831116}
          margin_min: [-32.456504821777344, -165.9925994873047, -5.17734432220459]
          bounds_hold: 0.04918032786885246
        paired:
          flights: 377
          paper:
            chatter: [12.683412551879883, 12.736676216125488, 1.324548363685608]
            sat_frac: 0.017760535702109337
            max_tilt_deg: 31.89920425415039
          tuned:
            chatter: [15.003767967224121, 16.057228088378906, 2.085512638092041]
            sat_frac: 0.026472168043255806
            max_tilt_deg: 58.56123733520508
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
          diverged: 91
          divergence_ci95: [0.14705714493684846, 0.21321141363454083]
          rms_late_mm: {mean: 9.705699236417574, p50: 9.337032213807106, p95: 14.927200973033905, p99: 17.223067954182635}
          tilt_deg: {p95: 12.508788108825684, max: 17.228857040405273}
          chatter: [14.063253001759001, 14.782532812014328, 2.109130599578033]
          sat_frac: {mean: 0.03227022714965983, max: 0.3686525523662567}
          margin_min: [-1.6972966194152832, -24.069133758544922, -5.01693058013916]
          bounds_hold: 0.07363420427553444
        paired:
          flights: 340
          paper:
            chatter: [11.804633140563965, 11.900345802307129, 1.308584451675415]
            sat_frac: 0.015396193601191044
            max_tilt_deg: 29.08963966369629
          tuned:
            chatter: [13.71255874633789, 14.504581451416016, 2.0598137378692627]
            sat_frac: 0.020886939018964767
            max_tilt_deg: 17.228857040405273
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.62 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.01x, 0.88x, 1.30x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 6.92 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.92x, 0.77x, 1.87x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 85 vs paper 134 of 512}
    'scenario3: tilt': {passed: false, detail: 'max 58.56 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.18x, 1.26x, 1.57x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0265 vs paper 0.0178 + 0.02}
  gate_passed: false
