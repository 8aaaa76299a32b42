k: [1.8262394666671753, 6.784005165100098, 17.821025848388672, 13.769468307495117, 2.2029972076416016,
  2.6057777404785156]
l: [1.1387572288513184, 19.4731502532959, 2.548408031463623]
Ld: [3.7151527404785156, 7.017384052276611, 1.7796586751937866, 3.4807355403900146, 6.404212474822998,
  9.328424453735352]
a:
- [1.2886948585510254, 1.6200170516967773]
- [21.207433700561523, 10.20645809173584]
- [79.28131866455078, 21.179319381713867]
- [528.2118530273438, 59.457759857177734]
- [1.2079555988311768, 1.6091880798339844]
- [38.374229431152344, 9.112241744995117]
eps: 0.2959866523742676
lead: 1.0
provenance:
  date: '2026-12-22T00:00:35+00:00'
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
  safety: 0.0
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
  law: sat
  mode: reverse
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 2.970970869064331
  loss_best: 1.6020209789276123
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
    safety: 0.0
    max_tilt: 0.4363323129985824
    w_tilt: 10.0
    max_chatter: 2.0
    chatter_margin: 0.1
    w_chatter: 10.0
    max_saturation: 0.02
    saturation_margin: 0.5
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 660.5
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
          rms_late_mm: {mean: 4.267839837666543, p50: 4.156139213591814, p95: 6.572498683817683, p99: 8.55453928001225}
          tilt_deg: {p95: 10.196690607070922, max: 16.709850311279297}
          chatter: [0.06276222664746456, 0.12452791761461413, 0.013234246038337005]
          sat_frac: {mean: 0.024915033751312876, max: 0.5241903066635132}
          margin_min: [0.7726126313209534, -1.6276111602783203, 0.922744631767273]
          bounds_hold: 0.978515625
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.06276223063468933, 0.12452791631221771, 0.013234245590865612]
            sat_frac: 0.02491503208875656
            max_tilt_deg: 16.709850311279297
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
          rms_late_mm: {mean: 4.293668886930391, p50: 4.177565453574061, p95: 6.621090020053087, p99: 8.632377898320556}
          tilt_deg: {p95: 10.195077991485595, max: 16.709524154663086}
          chatter: [0.06244318731842213, 0.130475872385432, 0.013481882278028934]
          sat_frac: {mean: 0.024977509017844568, max: 0.5229908227920532}
          margin_min: [0.7724558115005493, -1.4976177215576172, 0.944544792175293]
          bounds_hold: 0.978515625
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.06244318559765816, 0.13047587871551514, 0.013481882400810719]
            sat_frac: 0.024977508932352066
            max_tilt_deg: 16.709524154663086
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
          rms_late_mm: {mean: 368.4292614925653, p50: 368.4049993753433, p95: 369.23961490392685, p99: 369.2901274561882}
          tilt_deg: {p95: 7.569250988960266, max: 7.633010387420654}
          chatter: [0.029725613625487313, 0.02672645570419263, 0.005251794555988454]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0940738916397095, 16.81864356994629, 2.404618501663208]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.029725614935159683, 0.026726456359028816, 0.005251794122159481]
            sat_frac: 0.0
            max_tilt_deg: 7.633010387420654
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
          rms_late_mm: {mean: 368.44369885511696, p50: 368.4185892343521, p95: 369.25917714834213, p99: 369.3113774061203}
          tilt_deg: {p95: 7.544578099250794, max: 7.610287189483643}
          chatter: [0.02919348221621476, 0.026152177844778635, 0.0052364121647769934]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0935769081115723, 16.688858032226562, 2.4051413536071777]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.029193483293056488, 0.026152176782488823, 0.005236412398517132]
            sat_frac: 0.0
            max_tilt_deg: 7.610287189483643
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
          diverged: 121
          divergence_ci95: [0.201578409461584, 0.2750049566422799]
          rms_late_mm: {mean: 9.444702513125318, p50: 9.089160710573196, p95: 14.541180804371834, p99: 16.467568278312687}
          tilt_deg: {p95: 12.416728973388672, max: 17.120847702026367}
          chatter: [12.135246795156728, 12.825312054675559, 2.1722007646889945]
          sat_frac: {mean: 0.026302522367528638, max: 0.3582566976547241}
          margin_min: [-2.424110174179077, -33.88318634033203, -5.470872402191162]
          bounds_hold: 0.04859335038363171
        paired:
          flights: 363
          paper:
            chatter: [12.75851821899414, 12.806767463684082, 1.334733247756958]
            sat_frac: 0.016346078366041183
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [11.996376037597656, 12.717265129089355, 2.1587109565734863]
            sat_frac: 0.018920253962278366
            max_tilt_deg: 17.120847702026367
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
          diverged: 145
          divergence_ci95: [0.24590313536046604, 0.32373207676937765]
          rms_late_mm: {mean: 9.664619681539588, p50: 9.067925624549389, p95: 14.869320299476385, p99: 19.335999265313145}
          tilt_deg: {p95: 12.712366008758542, max: 79.12396240234375}
          chatter: [12.829462239787754, 12.713203319736657, 2.157570440048093]
          sat_frac: {mean: 0.026722825761650987, max: 0.3754498064517975}
          margin_min: [-176.71189880371094, -192864.953125, -19.702533721923828]
          bounds_hold: 0.07356948228882834
        paired:
          flights: 336
          paper:
            chatter: [11.856626510620117, 11.951729774475098, 1.3148545026779175]
            sat_frac: 0.014325221069157124
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [11.342103958129883, 11.927659034729004, 2.127741575241089]
            sat_frac: 0.016686182469129562
            max_tilt_deg: 24.871070861816406
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.71 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.97x, 0.91x, 1.31x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: false, detail: hold on 97.85 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.63 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.89x, 0.76x, 1.83x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 121 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 17.12 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.94x, 0.99x, 1.62x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0189 vs paper 0.0163 + 0.02}
  gate_passed: false
