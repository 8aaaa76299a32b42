k: [1.7513831853866577, 6.748298645019531, 17.924867630004883, 11.657886505126953, 2.1243226528167725,
  2.6845598220825195]
l: [1.126936435699463, 22.628496170043945, 2.649364471435547]
Ld: [3.561915636062622, 6.966972827911377, 2.1073288917541504, 3.7150473594665527, 6.343283653259277,
  8.920766830444336]
a:
- [1.2089382410049438, 1.554682970046997]
- [21.816505432128906, 9.709540367126465]
- [80.01831817626953, 21.00203514099121]
- [512.6212158203125, 58.467411041259766]
- [1.2512693405151367, 1.6778762340545654]
- [37.82109832763672, 8.785776138305664]
eps: 0.317813515663147
lead: 1.0
cross: 1.0
provenance:
  date: '2026-12-22T14:35:29+00:00'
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
  tune_lead: false
  tune_cross: false
  law: sat
  mode: reverse
  monitor: 0
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 120
  best_step: 119
  loss_start: 2.9715590476989746
  loss_best: 0.6531972885131836
  monitor_flights: [1610612736, 1610612736]
  monitor_loss_start: null
  monitor_loss_best: null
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
  wall_s: 1066.2
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.047008956713398, p50: 8.670510724186897, p95: 14.00404144078493, p99: 15.242387196049092}
          tilt_deg: {p95: 10.176102066040038, max: 16.643461227416992}
          chatter: [0.06446881750161992, 0.13630452765210066, 0.010110764371347614]
          sat_frac: {mean: 0.024914252828239114, max: 0.5197920799255371}
          margin_min: [0.6013331413269043, 1.1752796173095703, 0.18298053741455078]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 4.34898667640482, p50: 4.233025945723057, p95: 6.683715851977466, p99: 8.711559930816291}
          tilt_deg: {p95: 10.175237083435057, max: 16.69870948791504}
          chatter: [0.06116622955232742, 0.1236786230801954, 0.01330582732680341]
          sat_frac: {mean: 0.024923624219809426, max: 0.5237904787063599}
          margin_min: [0.756361722946167, 1.9875335693359375, 1.0059326887130737]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.061166226863861084, 0.12367862462997437, 0.013305826112627983]
            sat_frac: 0.024923622608184814
            max_tilt_deg: 16.69870948791504
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.156713195807242, p50: 8.736766409128904, p95: 14.302076678723095, p99: 15.706768818199633}
          tilt_deg: {p95: 10.174849224090575, max: 16.642921447753906}
          chatter: [0.0643260387259943, 0.14098467148141935, 0.010251578638417413]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011761426925659, 1.3140945434570312, 0.20025789737701416]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 4.370315143660264, p50: 4.246917320415378, p95: 6.730941613204776, p99: 8.768857913091777}
          tilt_deg: {p95: 10.173855018615722, max: 16.69835090637207}
          chatter: [0.060954254233365646, 0.12836810850421898, 0.013493280722286727]
          sat_frac: {mean: 0.02495173818715557, max: 0.5209916234016418}
          margin_min: [0.756045401096344, 2.0978775024414062, 1.0247946977615356]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.0609542541205883, 0.12836810946464539, 0.013493280857801437]
            sat_frac: 0.024951737374067307
            max_tilt_deg: 16.69835090637207
    scenario2:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.57860836433247, p50: 413.4766012430191, p95: 415.65907150506973, p99: 415.78924536705017}
          tilt_deg: {p95: 5.93965744972229, max: 6.021259784698486}
          chatter: [0.03332027119176928, 0.03502587787079392, 0.002870909927878529]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9488710761070251, 18.111759185791016, 1.9476559162139893]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 369.2039279267192, p50: 369.1778630018234, p95: 370.03434151411057, p99: 370.0862991809845}
          tilt_deg: {p95: 7.463056540489196, max: 7.530752182006836}
          chatter: [0.02782724638018408, 0.024993406506837346, 0.005291162866342347]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0801719427108765, 20.35725975036621, 2.5082178115844727]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.027827246114611626, 0.024993406608700752, 0.0052911629900336266]
            sat_frac: 0.0
            max_tilt_deg: 7.530752182006836
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.58240507543087, p50: 413.4793430566788, p95: 415.684449672699, p99: 415.8116805553436}
          tilt_deg: {p95: 5.927849984169006, max: 6.009801864624023}
          chatter: [0.03294038302919944, 0.034653603037440917, 0.0028660081552516203]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9493162035942078, 18.11251449584961, 1.9484037160873413]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 369.21516322763637, p50: 369.1885322332382, p95: 370.0505331158638, p99: 370.10309904813766}
          tilt_deg: {p95: 7.443464970588684, max: 7.512242794036865}
          chatter: [0.02742141721682856, 0.024522019517462468, 0.005283614704239881]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0798002481460571, 20.27186393737793, 2.508612632751465]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.027421418577432632, 0.024522019550204277, 0.005283614620566368]
            sat_frac: 0.0
            max_tilt_deg: 7.512242794036865
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.650832521448296, p50: 11.3451830111444, p95: 16.748073976486918, p99: 19.448270816355944}
          tilt_deg: {p95: 12.632909393310547, max: 31.90269660949707}
          chatter: [12.683481299687946, 12.73440035058077, 1.3247465808240195]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.2480316162109375, -119.4359130859375, -3.7165141105651855]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 107
          divergence_ci95: [0.17599824632674305, 0.24630487626196607]
          rms_late_mm: {mean: 9.460472557578742, p50: 9.137324057519436, p95: 14.610438421368597, p99: 17.946207001805288}
          tilt_deg: {p95: 12.50592803955078, max: 17.066864013671875}
          chatter: [12.464181896492287, 13.186454418559133, 2.0964838754983597]
          sat_frac: {mean: 0.02837284832135027, max: 0.3578568696975708}
          margin_min: [-2.4079511165618896, -21.77524757385254, -5.472933769226074]
          bounds_hold: 0.07901234567901234
        paired:
          flights: 372
          paper:
            chatter: [12.685425758361816, 12.735529899597168, 1.325427770614624]
            sat_frac: 0.01738336868584156
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [12.293743133544922, 13.054055213928223, 2.0811939239501953]
            sat_frac: 0.02051437459886074
            max_tilt_deg: 17.066864013671875
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742274978818083, p50: 11.338701471686363, p95: 17.116649076342583, p99: 20.87390199303627}
          tilt_deg: {p95: 12.85159969329834, max: 29.08015251159668}
          chatter: [11.80602716630505, 11.899327485092924, 1.308838833112521]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.881770610809326, -173.77137756347656, -3.5492496490478516]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 135
          divergence_ci95: [0.22736711813482202, 0.3034964914841968]
          rms_late_mm: {mean: 9.571939943956126, p50: 9.123750030994415, p95: 14.910407550632954, p99: 19.087885543704054}
          tilt_deg: {p95: 12.78732509613037, max: 19.404176712036133}
          chatter: [11.883304675630928, 12.474173600224665, 2.093722468345804]
          sat_frac: {mean: 0.027685477383513825, max: 0.3738504648208618}
          margin_min: [-2.393186330795288, -15.895845413208008, -5.227538585662842]
          bounds_hold: 0.11405835543766578
        paired:
          flights: 339
          paper:
            chatter: [11.820947647094727, 11.915925979614258, 1.3104017972946167]
            sat_frac: 0.014989874325692654
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [11.650036811828613, 12.25973129272461, 2.0590455532073975]
            sat_frac: 0.017670806497335434
            max_tilt_deg: 19.404176712036133
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.70 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.95x, 0.91x, 1.32x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.53 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.84x, 0.71x, 1.84x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 107 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 17.07 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.97x, 1.03x, 1.57x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0205 vs paper 0.0174 + 0.02}
  gate_passed: true
