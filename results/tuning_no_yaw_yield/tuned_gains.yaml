k: [2.0718328952789307, 7.844254016876221, 15.893465042114258, 11.567718505859375, 1.875775694847107,
  2.6268887519836426]
l: [1.3318896293640137, 24.13555335998535, 2.0817508697509766]
Ld: [3.3958022594451904, 6.326091289520264, 1.8421823978424072, 3.3864026069641113, 7.610668659210205,
  4.0]
a:
- [0.8286855220794678, 1.3145216703414917]
- [31.705284118652344, 13.501008033752441]
- [110.45144653320312, 23.989421844482422]
- [742.38330078125, 59.57783508300781]
- [0.915393054485321, 1.48079514503479]
- [34.139583587646484, 8.73835277557373]
eps: 0.3661489486694336
lead: [1.0, 1.25, 1.25, 1.0]
cross: 1.003851075345692
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
provenance:
  date: '2026-12-24T17:40:47+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_no_yaw_yield/blend.yaml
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
  loss_start: 0.682501494884491
  loss_best: 0.682501494884491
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
  wall_s: 14.6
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
          rms_late_mm: {mean: 3.0804049722519267, p50: 2.944455365650356, p95: 5.120681296102703, p99: 6.0475804377347195}
          tilt_deg: {p95: 10.351235771179198, max: 16.680055618286133}
          chatter: [0.0901009519220679, 0.13786308276030468, 0.011888669798281626]
          sat_frac: {mean: 0.025178209980367683, max: 0.5341863036155701}
          margin_min: [0.9930423498153687, 3.9373512268066406, 0.22546184062957764]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.09010095149278641, 0.13786306977272034, 0.011888669803738594]
            sat_frac: 0.02517821080982685
            max_tilt_deg: 16.680055618286133
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.15671435495824, p50: 8.736762218177319, p95: 14.30207951925695, p99: 15.706766545772552}
          tilt_deg: {p95: 10.17484517097473, max: 16.642900466918945}
          chatter: [0.06432604539440945, 0.14098468292650068, 0.010251578702082043]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011763215065002, 1.3140945434570312, 0.20025765895843506]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.0915938855287095, p50: 2.948799403384328, p95: 5.173663632012903, p99: 6.062982622534034}
          tilt_deg: {p95: 10.348585271835326, max: 16.678585052490234}
          chatter: [0.09002409053937299, 0.13907488894619746, 0.011900358423190482]
          sat_frac: {mean: 0.02511885862077179, max: 0.5329868197441101}
          margin_min: [0.9930999279022217, 3.9668636322021484, 0.23800313472747803]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604789733887, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642900466918945
          tuned:
            chatter: [0.09002409130334854, 0.1390748769044876, 0.011900357902050018]
            sat_frac: 0.025118857622146606
            max_tilt_deg: 16.678585052490234
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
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
          rms_late_mm: {mean: 392.9638786939904, p50: 392.9116725921631, p95: 393.51554214954376, p99: 393.6204716563225}
          tilt_deg: {p95: 5.413451504707337, max: 5.496330261230469}
          chatter: [0.02837364457809599, 0.03044139506528154, 0.0038989902295725187]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2953217029571533, 22.48499298095703, 1.8110238313674927]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.02837364375591278, 0.030441395938396454, 0.0038989901077002287]
            sat_frac: 0.0
            max_tilt_deg: 5.496330261230469
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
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
          rms_late_mm: {mean: 392.9655038518831, p50: 392.91319251060486, p95: 393.5191869735718, p99: 393.62610906362534}
          tilt_deg: {p95: 5.409671926498413, max: 5.491580486297607}
          chatter: [0.028256163277546875, 0.030307760807772866, 0.00389788270695135]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2953901290893555, 22.47201156616211, 1.8108429908752441]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.028256164863705635, 0.03030776046216488, 0.003897882765159011]
            sat_frac: 0.0
            max_tilt_deg: 5.491580486297607
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.650832449997623, p50: 11.3451830111444, p95: 16.748073976486918, p99: 19.448270816355944}
          tilt_deg: {p95: 12.632909393310547, max: 31.90269660949707}
          chatter: [12.683481317348582, 12.7344003152595, 1.3247465839777044]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.2480316162109375, -119.4359130859375, -3.7165141105651855]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 104
          divergence_ci95: [0.1705465380866688, 0.2401251037487928]
          rms_late_mm: {mean: 9.102748474106193, p50: 8.66633653640747, p95: 13.959085894748569, p99: 18.513028044253588}
          tilt_deg: {p95: 13.382389068603516, max: 64.82769012451172}
          chatter: [20.58853112716301, 21.48680995726118, 1.296971253758552]
          sat_frac: {mean: 0.05443802835218901, max: 0.5337864756584167}
          margin_min: [-21.50754737854004, -2387.826904296875, -10.275457382202148]
          bounds_hold: 0.022058823529411766
        paired:
          flights: 367
          paper:
            chatter: [12.629240036010742, 12.676498413085938, 1.3213140964508057]
            sat_frac: 0.01818128302693367
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [20.22551727294922, 21.262372970581055, 1.2857770919799805]
            sat_frac: 0.03695415332913399
            max_tilt_deg: 64.82769012451172
          tilted: {limit_deg: 25.0, paper: 1, tuned: 1, only_paper: 1, only_tuned: 1}
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742268376259947, p50: 11.338693089783192, p95: 17.116516828536987, p99: 20.873971283435825}
          tilt_deg: {p95: 12.851597785949707, max: 29.093475341796875}
          chatter: [11.806026928585645, 11.899327143895661, 1.3088388373075692]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.883750915527344, -173.7077178955078, -3.549251079559326]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 128
          divergence_ci95: [0.21444818972233134, 0.28927529813911007]
          rms_late_mm: {mean: 9.010483870345828, p50: 8.607697207480669, p95: 13.71250529773533, p99: 17.589088138192896}
          tilt_deg: {p95: 13.086550045013425, max: 17.865583419799805}
          chatter: [19.517316934963066, 20.27214544514815, 1.2878830581903458]
          sat_frac: {mean: 0.04827339865247874, max: 0.5353858470916748}
          margin_min: [-1.812474250793457, -59.278564453125, -6.139107704162598]
          bounds_hold: 0.028645833333333332
        paired:
          flights: 339
          paper:
            chatter: [11.796095848083496, 11.891674041748047, 1.308119535446167]
            sat_frac: 0.015866219997406006
            max_tilt_deg: 29.093475341796875
          tuned:
            chatter: [19.133869171142578, 20.00535011291504, 1.2730869054794312]
            sat_frac: 0.029102224856615067
            max_tilt_deg: 17.865583419799805
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 16.68 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.40x, 1.01x, 1.18x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 5.50 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.85x, 0.87x, 1.36x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 104 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '1 flights past 25 deg vs the paper''s 1 (only tuned 1,
        only paper 1: sign test p = 0.75, fails at <= 0.05); largest 64.83 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.60x, 1.68x, 0.97x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0370 vs paper 0.0182 + 0.02}
  gate_passed: true
