k: [2.0718328952789307, 7.844254016876221, 15.893465042114258, 11.567718505859375, 1.875775694847107,
  2.6268887519836426]
l: [1.3318896293640137, 24.13555335998535, 2.0817508697509766]
Ld: [3.3958022594451904, 6.326091289520264, 1.8421823978424072, 3.3864026069641113, 7.610668659210205,
  4.0]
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
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
provenance:
  date: '2026-12-24T12:08:42+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_chain_x1/blend.yaml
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
  tune_dlead: false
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
  loss_start: 0.6653760075569153
  loss_best: 0.6653760075569153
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
  wall_s: 38.4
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
          rms_late_mm: {mean: 3.2921792437718977, p50: 3.1720425467938185, p95: 5.316528375260532, p99: 7.034373269416391}
          tilt_deg: {p95: 10.469685173034668, max: 16.888690948486328}
          chatter: [0.07999797432785272, 0.13717771790834377, 0.011861943220537796]
          sat_frac: {mean: 0.025043888921572943, max: 0.5213914513587952}
          margin_min: [0.966177225112915, 3.771608352661133, 0.214959979057312]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.0799979716539383, 0.1371777057647705, 0.011861944571137428]
            sat_frac: 0.02504388988018036
            max_tilt_deg: 16.888690948486328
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
          rms_late_mm: {mean: 3.3044041867924534, p50: 3.1758254626765847, p95: 5.349506228230894, p99: 7.049902328290044}
          tilt_deg: {p95: 10.466111612319946, max: 16.8885555267334}
          chatter: [0.07990839276317274, 0.1398772020402248, 0.011916049164938158]
          sat_frac: {mean: 0.025058726514544105, max: 0.5209916234016418}
          margin_min: [0.9662728905677795, 3.834918975830078, 0.23113667964935303]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.07990839332342148, 0.13987720012664795, 0.01191604882478714]
            sat_frac: 0.025058727711439133
            max_tilt_deg: 16.8885555267334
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
          rms_late_mm: {mean: 395.43544314801693, p50: 395.3837752342224, p95: 395.95944434404373, p99: 396.0683983564377}
          tilt_deg: {p95: 5.3696033477783205, max: 5.4767961502075195}
          chatter: [0.027815077490231488, 0.029862179479096085, 0.003788309826177283]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2941211462020874, 21.99524688720703, 1.786329746246338]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.0278150774538517, 0.029862180352211, 0.003788309870287776]
            sat_frac: 0.0
            max_tilt_deg: 5.4767961502075195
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
          rms_late_mm: {mean: 395.4373827436939, p50: 395.38560807704926, p95: 395.96263468265533, p99: 396.07312619686127}
          tilt_deg: {p95: 5.3651488542556764, max: 5.471982955932617}
          chatter: [0.027656984952045605, 0.02970228047706769, 0.0037865035728827934]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2942090034484863, 21.971969604492188, 1.7867915630340576]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.027656985446810722, 0.029702279716730118, 0.0037865035701543093]
            sat_frac: 0.0
            max_tilt_deg: 5.471982955932617
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.650834183292416, p50: 11.345196515321732, p95: 16.748163942247622, p99: 19.448155090212826}
          tilt_deg: {p95: 12.632899951934814, max: 31.901830673217773}
          chatter: [12.683481341316586, 12.734400512049438, 1.324746588235179]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.247964859008789, -119.43011474609375, -3.716513156890869]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 106
          divergence_ci95: [0.1741797850792416, 0.24424617725838504]
          rms_late_mm: {mean: 9.45227115880698, p50: 9.11971926689148, p95: 14.52705217525363, p99: 16.254411451518536}
          tilt_deg: {p95: 13.008117437362671, max: 18.946794509887695}
          chatter: [14.590173753024322, 15.375277030644158, 1.454858862854577]
          sat_frac: {mean: 0.03394208818655736, max: 0.3650539815425873}
          margin_min: [-1.8911430835723877, -26.391572952270508, -7.167974472045898]
          bounds_hold: 0.014778325123152709
        paired:
          flights: 375
          paper:
            chatter: [12.688329696655273, 12.738914489746094, 1.3260220289230347]
            sat_frac: 0.01803758554160595
            max_tilt_deg: 31.901830673217773
          tuned:
            chatter: [14.409632682800293, 15.236164093017578, 1.444898247718811]
            sat_frac: 0.025249633938074112
            max_tilt_deg: 18.946794509887695
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742268370797644, p50: 11.338693089783192, p95: 17.116516828536987, p99: 20.873971283435825}
          tilt_deg: {p95: 12.851597785949707, max: 29.093475341796875}
          chatter: [11.806026936975742, 11.899327135505564, 1.3088388376571565]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.883750915527344, -173.7077178955078, -3.549251079559326]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 137
          divergence_ci95: [0.2310669116922363, 0.30755101842894744]
          rms_late_mm: {mean: 9.396740260223549, p50: 9.071624837815762, p95: 14.361546002328396, p99: 16.38110216706991}
          tilt_deg: {p95: 13.045713615417482, max: 17.212160110473633}
          chatter: [14.040615149180095, 14.692086439768474, 1.4513215066591898]
          sat_frac: {mean: 0.03091350114842256, max: 0.37265095114707947}
          margin_min: [-1.880514144897461, -24.400739669799805, -6.851018905639648]
          bounds_hold: 0.018666666666666668
        paired:
          flights: 340
          paper:
            chatter: [11.8145751953125, 11.909451484680176, 1.310111165046692]
            sat_frac: 0.01594303362071514
            max_tilt_deg: 29.093475341796875
          tuned:
            chatter: [13.75020694732666, 14.43982982635498, 1.4283243417739868]
            sat_frac: 0.02145259454846382
            max_tilt_deg: 17.212160110473633
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.89 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.24x, 1.01x, 1.17x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 5.48 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.83x, 0.85x, 1.32x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 106 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 18.95 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.14x, 1.20x, 1.09x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0252 vs paper 0.0180 + 0.02}
  gate_passed: true
