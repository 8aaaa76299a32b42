k: [1.5233111381530762, 5.582329750061035, 13.6331787109375, 20.099218368530273, 1.4670231342315674, 2.846055507659912]
l: [0.9306411743164062, 21.289833068847656, 2.903108835220337]
Ld: [5.298255443572998, 6.114340305328369, 3.6971447467803955, 4.213083267211914, 5.771935939788818, 5.870419502258301]
a:
- [1.1514768600463867, 1.4927330017089844]
- [26.01546287536621, 9.316534996032715]
- [79.09222412109375, 17.511884689331055]
- [511.0633544921875, 38.887577056884766]
- [1.2656006813049316, 1.6793205738067627]
- [31.094005584716797, 7.611839294433594]
eps: 0.21711181104183197
lead: 1.0
provenance:
  date: '2026-12-21T23:35:07+00:00'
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
  max_tilt: 25.0
  w_tilt: 10.0
  max_chatter: 2.0
  chatter_margin: 0.1
  w_chatter: 10.0
  max_saturation: 1.0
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
  best_step: 59
  loss_start: 2.9715590476989746
  loss_best: 1.6047239303588867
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
    max_saturation: 1.0
    saturation_margin: 0.5
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 594.6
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
          rms_late_mm: {mean: 3.781902361424727, p50: 3.6915806122124195, p95: 5.886033200658857, p99: 7.529512932524084}
          tilt_deg: {p95: 10.129468965530394, max: 16.790496826171875}
          chatter: [0.07507877860189183, 0.1240759034481016, 0.012353991927739116]
          sat_frac: {mean: 0.024865054027031874, max: 0.531387448310852}
          margin_min: [0.5951378345489502, 0.862335205078125, 1.080631136894226]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.07507877796888351, 0.12407590448856354, 0.012353992089629173]
            sat_frac: 0.024865053594112396
            max_tilt_deg: 16.790496826171875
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
          rms_late_mm: {mean: 3.8057832255162793, p50: 3.6973876412957907, p95: 5.912190233357251, p99: 7.5755177484825245}
          tilt_deg: {p95: 10.127813529968261, max: 16.790996551513672}
          chatter: [0.0741959106453578, 0.1259002267906908, 0.012456888577617065]
          sat_frac: {mean: 0.024854901826984133, max: 0.5293882489204407}
          margin_min: [0.5940260291099548, 1.0286808013916016, 1.104521632194519]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.07419590651988983, 0.12590022385120392, 0.01245688833296299]
            sat_frac: 0.024854902178049088
            max_tilt_deg: 16.790996551513672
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
          rms_late_mm: {mean: 369.3550714524463, p50: 369.33383345603943, p95: 370.10850459337234, p99: 370.15422880649567}
          tilt_deg: {p95: 7.672668886184693, max: 7.7274885177612305}
          chatter: [0.037331683070078725, 0.03474432725124643, 0.005267803149763495]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.8736701607704163, 19.201459884643555, 2.7357289791107178]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.03733168542385101, 0.03474432975053787, 0.005267803091555834]
            sat_frac: 0.0
            max_tilt_deg: 7.7274885177612305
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
          rms_late_mm: {mean: 369.37590065645054, p50: 369.3544715642929, p95: 370.13750970363617, p99: 370.1842561364174}
          tilt_deg: {p95: 7.620302844047546, max: 7.677571773529053}
          chatter: [0.03584540348674636, 0.03307277711428469, 0.005227797249972355]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.8737163543701172, 19.370847702026367, 2.7440452575683594]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.035845402628183365, 0.03307277709245682, 0.005227797199040651]
            sat_frac: 0.0
            max_tilt_deg: 7.677571773529053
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
          diverged: 141
          divergence_ci95: [0.23847771208650909, 0.3156488590390047]
          rms_late_mm: {mean: 8.720592611953817, p50: 8.268923498690128, p95: 13.554041739553213, p99: 14.752452913671734}
          tilt_deg: {p95: 12.984750270843506, max: 51.714874267578125}
          chatter: [23.105110903634536, 23.08748854716833, 2.275918559886696]
          sat_frac: {mean: 0.05655419756721133, max: 0.3862454891204834}
          margin_min: [-11.424142837524414, -523.3427734375, -6.200108528137207]
          bounds_hold: 0.02425876010781671
        paired:
          flights: 350
          paper:
            chatter: [12.426236152648926, 12.490876197814941, 1.3043324947357178]
            sat_frac: 0.01669275015592575
            max_tilt_deg: 16.890230178833008
          tuned:
            chatter: [23.035686492919922, 23.150394439697266, 2.2771315574645996]
            sat_frac: 0.04892443120479584
            max_tilt_deg: 46.880340576171875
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
          diverged: 158
          divergence_ci95: [0.27013248750358254, 0.34990580789033354]
          rms_late_mm: {mean: 8.634312464434675, p50: 8.270253892987967, p95: 13.409848930314181, p99: 14.790638452395797}
          tilt_deg: {p95: 12.407026910781859, max: 48.97017288208008}
          chatter: [19.600371913047834, 19.716309841069798, 2.2464833528982044]
          sat_frac: {mean: 0.0448679280293695, max: 0.39024388790130615}
          margin_min: [-13.423199653625488, -447.4848937988281, -5.256403923034668]
          bounds_hold: 0.0480225988700565
        paired:
          flights: 330
          paper:
            chatter: [11.660797119140625, 11.75882625579834, 1.2914975881576538]
            sat_frac: 0.015247234143316746
            max_tilt_deg: 16.883047103881836
          tuned:
            chatter: [19.546375274658203, 19.757492065429688, 2.249352216720581]
            sat_frac: 0.03617704287171364
            max_tilt_deg: 48.97017288208008
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.79 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.16x, 0.91x, 1.22x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.73 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 1.12x, 0.99x, 1.83x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: false, detail: tuned 141 vs paper 134 of 512}
    'scenario3: tilt': {passed: false, detail: 'max 46.88 deg, limit 25 (the larger of 25 and the paper''s
        16.89)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.85x, 1.85x, 1.75x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0489 vs paper 0.0167 + 1}
  gate_passed: false
