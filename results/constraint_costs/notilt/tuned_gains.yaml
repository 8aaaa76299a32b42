k: [1.8537876605987549, 6.63284158706665, 17.195621490478516, 11.917572021484375, 1.8920588493347168,
  2.6979360580444336]
l: [1.1089942455291748, 22.199874877929688, 2.6659834384918213]
Ld: [4.002588748931885, 6.135494709014893, 2.126044273376465, 4.227481842041016, 6.005139350891113, 7.41271448135376]
a:
- [1.1150261163711548, 1.4302520751953125]
- [21.468238830566406, 10.120296478271484]
- [73.85945892333984, 19.43935775756836]
- [471.04156494140625, 52.33728790283203]
- [1.2905534505844116, 1.6433621644973755]
- [34.15317916870117, 7.503911972045898]
eps: 0.3028948903083801
lead: 1.0
provenance:
  date: '2026-12-21T23:47:16+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: /tmp/tl145/tree/tuning/default_uncertainty.yaml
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
  max_tilt: 90.0
  w_tilt: 10.0
  max_chatter: 2.0
  chatter_margin: 0.1
  w_chatter: 10.0
  max_saturation: 0.02
  saturation_margin: 0.5
  w_saturation: 10.0
  tune_filters: true
  tune_lead: false
  law: sat
  mode: reverse
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 58
  loss_start: 2.9715590476989746
  loss_best: 0.6781017780303955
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
    max_tilt: 1.5707963267948966
    w_tilt: 10.0
    max_chatter: 2.0
    chatter_margin: 0.1
    w_chatter: 10.0
    max_saturation: 0.02
    saturation_margin: 0.5
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 606.1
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
          rms_late_mm: {mean: 4.443524676617017, p50: 4.310299875214696, p95: 6.821617088280617, p99: 8.843836449086666}
          tilt_deg: {p95: 10.202105093002318, max: 16.711042404174805}
          chatter: [0.059769200433947844, 0.1222577493681456, 0.013387459465775464]
          sat_frac: {mean: 0.024900196242015227, max: 0.5233906507492065}
          margin_min: [0.7537961602210999, 2.3536033630371094, 0.9704110622406006]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.05976920202374458, 0.12225775420665741, 0.013387459330260754]
            sat_frac: 0.024900196120142937
            max_tilt_deg: 16.711042404174805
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
          rms_late_mm: {mean: 4.466972517320755, p50: 4.325039917603135, p95: 6.893224082887172, p99: 8.886760072782634}
          tilt_deg: {p95: 10.200291538238526, max: 16.710710525512695}
          chatter: [0.05952271920250496, 0.12665409457258647, 0.013553481311646465]
          sat_frac: {mean: 0.024924405275669415, max: 0.5197920799255371}
          margin_min: [0.753614604473114, 2.5132217407226562, 0.9903173446655273]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.05952271819114685, 0.12665410339832306, 0.013553481549024582]
            sat_frac: 0.02492440491914749
            max_tilt_deg: 16.710710525512695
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
          rms_late_mm: {mean: 371.5289217652753, p50: 371.4993745088577, p95: 372.3927244544029, p99: 372.44541198015213}
          tilt_deg: {p95: 7.004792380332947, max: 7.064976215362549}
          chatter: [0.027251478524703998, 0.023948299973199028, 0.00539483126703999]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0661413669586182, 20.095443725585938, 2.527545928955078]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.027251478284597397, 0.023948300629854202, 0.005394831299781799]
            sat_frac: 0.0
            max_tilt_deg: 7.064976215362549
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
          rms_late_mm: {mean: 371.54013133840635, p50: 371.509313583374, p95: 372.40944504737854, p99: 372.46296256780624}
          tilt_deg: {p95: 6.985834693908691, max: 7.047342777252197}
          chatter: [0.026856190779653843, 0.02353748296991398, 0.005393979567998031]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0659699440002441, 20.022411346435547, 2.526782751083374]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.026856189593672752, 0.02353748306632042, 0.0053939796052873135]
            sat_frac: 0.0
            max_tilt_deg: 7.047342777252197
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
          rms_late_mm: {mean: 9.565213930873592, p50: 9.23000555485487, p95: 14.701732993125914, p99: 16.627706959843632}
          tilt_deg: {p95: 12.594900894165038, max: 17.043977737426758}
          chatter: [12.374175056410424, 13.324917372950802, 1.987036167986599]
          sat_frac: {mean: 0.02790389996205951, max: 0.36185526847839355}
          margin_min: [-2.0052313804626465, -21.136363983154297, -5.275360107421875]
          bounds_hold: 0.07160493827160494
        paired:
          flights: 374
          paper:
            chatter: [12.69773006439209, 12.747621536254883, 1.3266891241073608]
            sat_frac: 0.01757371798157692
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [12.23296070098877, 13.223246574401855, 1.9764761924743652]
            sat_frac: 0.02062918059527874
            max_tilt_deg: 17.043977737426758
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
          diverged: 133
          divergence_ci95: [0.22367113196759586, 0.299438157149258]
          rms_late_mm: {mean: 9.696911963926613, p50: 9.20521654188633, p95: 14.835781976580614, p99: 19.249440543353558}
          tilt_deg: {p95: 12.745493507385252, max: 51.58713150024414}
          chatter: [11.752572361586276, 12.507818214497025, 1.9867142407434912]
          sat_frac: {mean: 0.027401176531919546, max: 0.3702518939971924}
          margin_min: [-14.582472801208496, -344.98223876953125, -5.061160087585449]
          bounds_hold: 0.11081794195250659
        paired:
          flights: 340
          paper:
            chatter: [11.804634094238281, 11.900345802307129, 1.308584451675415]
            sat_frac: 0.015396193601191044
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [11.511713981628418, 12.284256935119629, 1.9503048658370972]
            sat_frac: 0.01762589067220688
            max_tilt_deg: 17.037555694580078
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.71 deg, limit 90 (the larger of 90 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.93x, 0.90x, 1.32x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.06 deg, limit 90 (the larger of 90 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.82x, 0.68x, 1.88x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 107 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 17.04 deg, limit 90 (the larger of 90 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.96x, 1.04x, 1.49x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0206 vs paper 0.0176 + 0.02}
  gate_passed: true
