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
provenance:
  date: '2026-12-24T04:41:34+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_no_dlead/blend.yaml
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
  loss_start: 0.6851214170455933
  loss_best: 0.6851214170455933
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
  wall_s: 26.5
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
          rms_late_mm: {mean: 4.26679299926036, p50: 4.163331119343638, p95: 6.394041306339203, p99: 7.882169671356678}
          tilt_deg: {p95: 10.145740365982055, max: 16.54556655883789}
          chatter: [0.06944654976541642, 0.11950829017587239, 0.01145442381130124]
          sat_frac: {mean: 0.02500327977213601, max: 0.5281887054443359}
          margin_min: [0.9666352272033691, 3.9393310546875, 0.23410820960998535]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.06944654881954193, 0.1195082888007164, 0.011454423889517784]
            sat_frac: 0.025003280490636826
            max_tilt_deg: 16.54556655883789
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
          rms_late_mm: {mean: 4.283327320081298, p50: 4.172455985099077, p95: 6.449455837719142, p99: 7.888594297692181}
          tilt_deg: {p95: 10.144449138641358, max: 16.543153762817383}
          chatter: [0.06934084831300424, 0.12147643640491879, 0.01148943398220581]
          sat_frac: {mean: 0.025024365108038182, max: 0.5277888774871826}
          margin_min: [0.9667443037033081, 3.999818801879883, 0.24880588054656982]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.06934085488319397, 0.1214764341711998, 0.01148943416774273]
            sat_frac: 0.02502436563372612
            max_tilt_deg: 16.543153762817383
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
          rms_late_mm: {mean: 395.40450664935634, p50: 395.3704982995987, p95: 396.1636781692505, p99: 396.2092500925064}
          tilt_deg: {p95: 5.396118807792663, max: 5.441102981567383}
          chatter: [0.027656858876071055, 0.027520339792317827, 0.003782296061672241]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2950563430786133, 22.529626846313477, 2.0012426376342773]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.027656858786940575, 0.02752033993601799, 0.00378229608759284]
            sat_frac: 0.0
            max_tilt_deg: 5.441102981567383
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
          rms_late_mm: {mean: 395.4065741272643, p50: 395.3722268342972, p95: 396.16922438144684, p99: 396.2139853835106}
          tilt_deg: {p95: 5.392457032203675, max: 5.437709808349609}
          chatter: [0.027525919500476448, 0.027401706493037636, 0.0037808077368026716]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.29514479637146, 22.519699096679688, 2.0011515617370605]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.027525918558239937, 0.02740170620381832, 0.0037808078341186047]
            sat_frac: 0.0
            max_tilt_deg: 5.437709808349609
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
          diverged: 104
          divergence_ci95: [0.1705465380866688, 0.2401251037487928]
          rms_late_mm: {mean: 9.525532431343533, p50: 9.151474107056856, p95: 14.438858721405266, p99: 17.337955124676235}
          tilt_deg: {p95: 12.847475814819335, max: 17.40699005126953}
          chatter: [14.67786325076047, 15.463022478655272, 1.4580605237507354]
          sat_frac: {mean: 0.03298092511363839, max: 0.3650539815425873}
          margin_min: [-1.883422613143921, -26.521116256713867, -7.007613182067871]
          bounds_hold: 0.022058823529411766
        paired:
          flights: 376
          paper:
            chatter: [12.702483177185059, 12.752017974853516, 1.3273743391036987]
            sat_frac: 0.018270350992679596
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [14.466022491455078, 15.297663688659668, 1.4461978673934937]
            sat_frac: 0.02400422841310501
            max_tilt_deg: 17.40699005126953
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
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 9.481929909689205, p50: 9.09331301227212, p95: 14.399076392874122, p99: 16.451919339597236}
          tilt_deg: {p95: 12.8944664478302, max: 17.943578720092773}
          chatter: [14.096424749919347, 14.74778330389154, 1.452668556618312]
          sat_frac: {mean: 0.03020590701923957, max: 0.36905238032341003}
          margin_min: [-1.8736364841461182, -27.4953670501709, -6.685503959655762]
          bounds_hold: 0.03439153439153439
        paired:
          flights: 340
          paper:
            chatter: [11.8145751953125, 11.909451484680176, 1.310111165046692]
            sat_frac: 0.01594303362071514
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [13.785845756530762, 14.479219436645508, 1.428179144859314]
            sat_frac: 0.020055506378412247
            max_tilt_deg: 17.943578720092773
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.55 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.08x, 0.88x, 1.13x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 5.44 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.83x, 0.79x, 1.32x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 104 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 17.41 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.14x, 1.20x, 1.09x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0240 vs paper 0.0183 + 0.02}
  gate_passed: true
