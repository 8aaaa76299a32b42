k: [2.0718328952789307, 7.844254016876221, 15.893465042114258, 11.567718505859375, 1.875775694847107,
  2.6268887519836426]
l: [1.3318896293640137, 24.13555335998535, 2.0817508697509766]
Ld: [3.3958022594451904, 6.326091289520264, 1.8421823978424072, 3.3864026069641113, 7.610668659210205,
  8.330804824829102]
a:
- [0.8286855220794678, 1.3145216703414917]
- [23.973751068115234, 11.740007400512695]
- [83.51716613769531, 20.860366821289062]
- [561.3484497070312, 51.80681610107422]
- [0.915393054485321, 1.48079514503479]
- [34.139583587646484, 8.73835277557373]
eps: 0.3661489486694336
lead: 1.1171084664629678
cross: 1.003851075345692
provenance:
  date: '2026-12-24T02:00:15+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_t025/blend.yaml
  airframe: null
  seeds: 2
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
  tune_filters: true
  tune_lead: false
  tune_cross: false
  law: sat
  mode: reverse
  monitor: 0
  resample: false
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741826]
  validation_flights: [0, 512]
  steps: 1
  best_step: 0
  loss_start: 0.579220712184906
  loss_best: 0.579220712184906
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
    chatter_margin: 0.0
    w_chatter: 10.0
    max_saturation: 0.02
    saturation_margin: 0.0
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 6.5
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
          rms_late_mm: {mean: 4.256289201521213, p50: 4.151693312451243, p95: 6.383321224711835, p99: 7.867486383765936}
          tilt_deg: {p95: 10.145139122009278, max: 16.545869827270508}
          chatter: [0.06945133106273715, 0.12142775677057216, 0.011373353174349177]
          sat_frac: {mean: 0.024953300087872776, max: 0.526989221572876}
          margin_min: [0.9636728763580322, 3.314098358154297, 0.42055320739746094]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.06945133209228516, 0.1214277595281601, 0.011373353190720081]
            sat_frac: 0.02495330013334751
            max_tilt_deg: 16.545869827270508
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
          rms_late_mm: {mean: 4.273459003570679, p50: 4.16538561694324, p95: 6.425003381446004, p99: 7.8846202325075865}
          tilt_deg: {p95: 10.14387912750244, max: 16.543434143066406}
          chatter: [0.06934615848877002, 0.12369844487693626, 0.01142630229878705]
          sat_frac: {mean: 0.024961890314443735, max: 0.5257896780967712}
          margin_min: [0.9635652303695679, 3.377046585083008, 0.4342540502548218]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.06934615969657898, 0.12369844317436218, 0.011426301673054695]
            sat_frac: 0.024961890652775764
            max_tilt_deg: 16.543434143066406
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
          rms_late_mm: {mean: 395.4045351711102, p50: 395.3705132007599, p95: 396.1637184023857, p99: 396.20924681425095}
          tilt_deg: {p95: 5.397224736213684, max: 5.44143009185791}
          chatter: [0.02766200829864829, 0.02753105370902631, 0.0036979285323468503]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.295060396194458, 22.53996467590332, 2.017568349838257]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.027662009000778198, 0.027531053870916367, 0.0036979285068809986]
            sat_frac: 0.0
            max_tilt_deg: 5.44143009185791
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
          rms_late_mm: {mean: 395.406608004123, p50: 395.3722417354584, p95: 396.1692050099373, p99: 396.2140282988548}
          tilt_deg: {p95: 5.39346866607666, max: 5.438037395477295}
          chatter: [0.027530205950824893, 0.02741340453394514, 0.0036962761041650083]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.295145034790039, 22.529888153076172, 2.0174527168273926]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.027530206367373466, 0.02741340361535549, 0.0036962758749723434]
            sat_frac: 0.0
            max_tilt_deg: 5.438037395477295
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
          diverged: 103
          divergence_ci95: [0.1687317782031719, 0.23806270338120725]
          rms_late_mm: {mean: 9.705551207739596, p50: 9.208225645124912, p95: 15.183963440358632, p99: 18.665820285677917}
          tilt_deg: {p95: 12.909445190429686, max: 17.194793701171875}
          chatter: [14.759641716124667, 15.52527603485182, 1.9730640438483222]
          sat_frac: {mean: 0.034707877138278886, max: 0.38744503259658813}
          margin_min: [-2.6548118591308594, -53.140106201171875, -6.99913215637207]
          bounds_hold: 0.022004889975550123
        paired:
          flights: 375
          paper:
            chatter: [12.68832778930664, 12.738914489746094, 1.3260221481323242]
            sat_frac: 0.01803758554160595
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [14.453474998474121, 15.28034782409668, 1.9476304054260254]
            sat_frac: 0.024285754188895226
            max_tilt_deg: 17.194793701171875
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
          diverged: 129
          divergence_ci95: [0.21629080364256667, 0.2913098444699571]
          rms_late_mm: {mean: 9.716194148562051, p50: 9.140492416918278, p95: 15.263775642961258, p99: 21.276324354112152}
          tilt_deg: {p95: 13.045619773864745, max: 24.437191009521484}
          chatter: [14.110698312754419, 14.757671798178173, 1.9611214097423901]
          sat_frac: {mean: 0.031770059464416675, max: 0.3654538094997406}
          margin_min: [-3.4166908264160156, -117.32010650634766, -6.675531387329102]
          bounds_hold: 0.033942558746736295
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.89932632446289, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [13.775602340698242, 14.464920997619629, 1.924428105354309]
            sat_frac: 0.020659184083342552
            max_tilt_deg: 24.437191009521484
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.55 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.08x, 0.89x, 1.12x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 5.44 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.83x, 0.79x, 1.29x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 103 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 17.19 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.14x, 1.20x, 1.47x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0243 vs paper 0.0180 + 0.02}
  gate_passed: true
