k: [1.8220573663711548, 8.318090438842773, 19.09225845336914, 7.668982982635498, 2.4923574924468994, 2.8691399097442627]
l: [1.365276575088501, 24.079042434692383, 2.730267286300659]
Ld: [3.492870330810547, 7.718760013580322, 1.3181356191635132, 4.106299877166748, 6.836459159851074, 11.363308906555176]
a:
- [1.1061084270477295, 1.4006463289260864]
- [37.19939422607422, 16.216304779052734]
- [109.81925201416016, 34.445255279541016]
- [781.94970703125, 98.2157211303711]
- [1.1252782344818115, 1.3250150680541992]
- [37.564979553222656, 8.710623741149902]
eps: 0.38865038752555847
lead: 1.0258126258850098
provenance:
  date: '2026-12-21T22:24:52+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: /tmp/tl145/tree/tuning/default_uncertainty.yaml
  vary: []
  init: results/sensitivity/headline_chain1.45_lead1.5.yaml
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
  tune_lead: true
  law: sat
  mode: reverse
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 47.954891204833984
  loss_best: 0.6360751390457153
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
  wall_s: 623.0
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
          rms_late_mm: {mean: 4.222343143737817, p50: 4.095576237887144, p95: 6.634743022732436, p99: 8.553886292502282}
          tilt_deg: {p95: 10.214990615844727, max: 16.7335147857666}
          chatter: [0.056658849949599244, 0.11734860279102577, 0.013333993904780073]
          sat_frac: {mean: 0.025000936853757594, max: 0.5265893936157227}
          margin_min: [0.9910537600517273, 3.778024673461914, 1.138508915901184]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.056658849120140076, 0.11734860390424728, 0.013333993963897228]
            sat_frac: 0.025000935420393944
            max_tilt_deg: 16.7335147857666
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
          rms_late_mm: {mean: 4.238587512418235, p50: 4.108513938263059, p95: 6.657331297174096, p99: 8.618012666702269}
          tilt_deg: {p95: 10.214641189575195, max: 16.733259201049805}
          chatter: [0.056579735573905054, 0.12110065700107953, 0.01347158481257793]
          sat_frac: {mean: 0.02499547059778706, max: 0.5241903066635132}
          margin_min: [0.9902105331420898, 3.9282760620117188, 1.1574088335037231]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.05657973513007164, 0.12110066413879395, 0.013471584767103195]
            sat_frac: 0.0249954704195261
            max_tilt_deg: 16.733259201049805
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
          rms_late_mm: {mean: 370.3393225441687, p50: 370.31880021095276, p95: 371.0860401391983, p99: 371.1407732963562}
          tilt_deg: {p95: 7.000779390335083, max: 7.073532581329346}
          chatter: [0.02567526584607549, 0.02396623844470014, 0.005322472794432542]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.3241477012634277, 21.279325485229492, 2.6070973873138428]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.02567526511847973, 0.023966237902641296, 0.005322472658008337]
            sat_frac: 0.0
            max_tilt_deg: 7.073532581329346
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
          rms_late_mm: {mean: 370.34548964584246, p50: 370.3247904777527, p95: 371.0950776934624, p99: 371.151787340641}
          tilt_deg: {p95: 6.990476155281067, max: 7.063612937927246}
          chatter: [0.025532446168654133, 0.023750882512104, 0.005319550962667563]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.323986291885376, 21.201663970947266, 2.606677770614624]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.025532446801662445, 0.02375088259577751, 0.005319550633430481]
            sat_frac: 0.0
            max_tilt_deg: 7.063612937927246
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
          diverged: 111
          divergence_ci95: [0.18328405527165026, 0.2545277083213888]
          rms_late_mm: {mean: 9.542003820912722, p50: 9.081312455236912, p95: 14.52298928052187, p99: 20.034117624163628}
          tilt_deg: {p95: 12.350546836853027, max: 22.995847702026367}
          chatter: [13.31919590315022, 14.238471560347406, 2.3153776040398273]
          sat_frac: {mean: 0.028200191183206148, max: 0.3610555827617645}
          margin_min: [-2.5380022525787354, -20.936716079711914, -6.0158281326293945]
          bounds_hold: 0.10723192019950124
        paired:
          flights: 364
          paper:
            chatter: [12.744806289672852, 12.795432090759277, 1.3328092098236084]
            sat_frac: 0.01670101098716259
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [13.07155990600586, 14.014546394348145, 2.2881999015808105]
            sat_frac: 0.018333325162529945
            max_tilt_deg: 22.995847702026367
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
          diverged: 132
          divergence_ci95: [0.2218245837223504, 0.29740754514342094]
          rms_late_mm: {mean: 9.60836018692996, p50: 9.13707772269845, p95: 14.739089552313091, p99: 20.289817638695236}
          tilt_deg: {p95: 12.366068744659426, max: 16.974348068237305}
          chatter: [13.051314401626588, 13.804405576304385, 2.3224831508962733]
          sat_frac: {mean: 0.027431132686079333, max: 0.380647748708725}
          margin_min: [-2.5322132110595703, -25.6320858001709, -5.5739850997924805]
          bounds_hold: 0.1368421052631579
        paired:
          flights: 334
          paper:
            chatter: [11.870647430419922, 11.968423843383789, 1.3171626329421997]
            sat_frac: 0.014227841049432755
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [12.64907169342041, 13.42130184173584, 2.2639098167419434]
            sat_frac: 0.01577811874449253
            max_tilt_deg: 16.974348068237305
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.73 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.88x, 0.86x, 1.32x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.07 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.77x, 0.68x, 1.85x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 111 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 23.00 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.03x, 1.10x, 1.72x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0183 vs paper 0.0167 + 0.02}
  gate_passed: true
