k: [1.8598365783691406, 6.35754919052124, 14.940630912780762, 10.122746467590332, 2.4310426712036133,
  2.2002885341644287]
l: [1.1035975217819214, 21.721071243286133, 2.0368707180023193]
Ld: [3.3106884956359863, 5.448250770568848, 0.9930101037025452, 3.753183126449585, 7.392506122589111,
  11.876324653625488]
a:
- [1.1201105117797852, 1.4533579349517822]
- [22.47783660888672, 10.550548553466797]
- [65.3164291381836, 16.700334548950195]
- [422.89276123046875, 41.74999237060547]
- [1.244619607925415, 1.6661068201065063]
- [43.32863998413086, 10.871800422668457]
eps: 0.2912784814834595
provenance:
  date: '2026-12-16T09:34:30+00:00'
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
  optimizer: lm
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
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 12
  best_step: 11
  loss_start: 2.9715592861175537
  loss_best: 1.621793508529663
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
  wall_s: 1030.5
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
          rms_late_mm: {mean: 4.334040668254602, p50: 4.222083138301969, p95: 6.669343449175357, p99: 8.705401020124555}
          tilt_deg: {p95: 10.20393385887146, max: 16.74127960205078}
          chatter: [0.06834820654330542, 0.13108442551310873, 0.013502905962013756]
          sat_frac: {mean: 0.02490253892574401, max: 0.5233906507492065}
          margin_min: [0.7120704650878906, 1.1880016326904297, 0.46798813343048096]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643457412719727
          tuned:
            chatter: [0.06834820657968521, 0.13108442723751068, 0.013502906076610088]
            sat_frac: 0.02490253746509552
            max_tilt_deg: 16.74127960205078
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
          rms_late_mm: {mean: 4.362152343901471, p50: 4.24022157676518, p95: 6.732046487741171, p99: 8.766828421503305}
          tilt_deg: {p95: 10.202606868743896, max: 16.74054527282715}
          chatter: [0.06786695449409308, 0.13717398280277848, 0.01376428096955351]
          sat_frac: {mean: 0.024917376669691294, max: 0.5193922519683838}
          margin_min: [0.7111008167266846, 1.3347148895263672, 0.4774078130722046]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604044675827, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642892837524414
          tuned:
            chatter: [0.06786695122718811, 0.13717398047447205, 0.013764280825853348]
            sat_frac: 0.024917375296354294
            max_tilt_deg: 16.74054527282715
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
          rms_late_mm: {mean: 372.1189207280986, p50: 372.0947802066803, p95: 372.8872373700142, p99: 372.9344508051872}
          tilt_deg: {p95: 7.29261212348938, max: 7.360294818878174}
          chatter: [0.037999667816620786, 0.03233176242065383, 0.005264230573629902]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0525407791137695, 19.189777374267578, 1.9093536138534546]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027792930603, 0.03502587229013443, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259307861328
          tuned:
            chatter: [0.03799966722726822, 0.032331760972738266, 0.005264231003820896]
            sat_frac: 0.0
            max_tilt_deg: 7.360294818878174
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
          rms_late_mm: {mean: 372.13067756965756, p50: 372.1058815717697, p95: 372.9042783379555, p99: 372.95320361852646}
          tilt_deg: {p95: 7.27020046710968, max: 7.3371968269348145}
          chatter: [0.03722433698203531, 0.031778470176504925, 0.00524134895476891]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0529675483703613, 19.11833953857422, 1.9090189933776855]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465361148118973, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009802341461182
          tuned:
            chatter: [0.037224337458610535, 0.03177846968173981, 0.0052413493394851685]
            sat_frac: 0.0
            max_tilt_deg: 7.3371968269348145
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
          diverged: 128
          divergence_ci95: [0.21444818972233134, 0.28927529813911007]
          rms_late_mm: {mean: 9.728021944586848, p50: 9.309150278568268, p95: 14.924669079482555, p99: 18.392680492252115}
          tilt_deg: {p95: 12.45068607330322, max: 28.459577560424805}
          chatter: [11.62861613680919, 12.745794720947742, 2.2133101923391223]
          sat_frac: {mean: 0.025839663881924935, max: 0.3650539815425873}
          margin_min: [-1.6454094648361206, -107.63484191894531, -5.881958961486816]
          bounds_hold: 0.0234375
        paired:
          flights: 366
          paper:
            chatter: [12.701313018798828, 12.746274948120117, 1.3274041414260864]
            sat_frac: 0.016114866361021996
            max_tilt_deg: 31.89920425415039
          tuned:
            chatter: [11.534302711486816, 12.680646896362305, 2.202099323272705]
            sat_frac: 0.01954190991818905
            max_tilt_deg: 28.459577560424805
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
          diverged: 161
          divergence_ci95: [0.2757440988618599, 0.35592567728530355]
          rms_late_mm: {mean: 9.72527352710947, p50: 9.223196655511856, p95: 15.198915265500546, p99: 19.698617979884148}
          tilt_deg: {p95: 12.7047119140625, max: 17.107166290283203}
          chatter: [10.990434971290437, 11.87265933680738, 2.1953648209911467]
          sat_frac: {mean: 0.025651277984861297, max: 0.3894442319869995}
          margin_min: [-1.6217299699783325, -15.476381301879883, -5.736546516418457]
          bounds_hold: 0.02849002849002849
        paired:
          flights: 333
          paper:
            chatter: [11.845173835754395, 11.942916870117188, 1.3138712644577026]
            sat_frac: 0.014265764504671097
            max_tilt_deg: 29.08963966369629
          tuned:
            chatter: [10.89240837097168, 11.798487663269043, 2.181272506713867]
            sat_frac: 0.017384037375450134
            max_tilt_deg: 17.107166290283203
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.74 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.06x, 0.96x, 1.34x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.36 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 1.14x, 0.92x, 1.83x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 128 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 28.46 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.91x, 0.99x, 1.66x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0195 vs paper 0.0161 + 0.02}
  gate_passed: true
