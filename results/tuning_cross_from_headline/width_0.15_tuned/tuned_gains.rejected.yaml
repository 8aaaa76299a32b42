k: [1.9380781650543213, 5.338696479797363, 17.259063720703125, 11.377530097961426, 2.8098697662353516,
  2.349133253097534]
l: [0.8876503705978394, 25.837526321411133, 2.2531938552856445]
Ld: [3.525078058242798, 11.501401901245117, 0.5656874179840088, 2.494173288345337, 8.235772132873535,
  13.57596206665039]
a:
- [1.3842859268188477, 1.7344564199447632]
- [33.08197784423828, 16.115819931030273]
- [113.31852722167969, 22.789199829101562]
- [758.8118896484375, 68.10536193847656]
- [1.296539068222046, 1.796849250793457]
- [77.81452941894531, 20.041791915893555]
eps: 0.32634466886520386
lead: 1.0
cross: 0.4233856797218323
provenance:
  date: '2026-12-22T10:29:16+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: /tmp/wz/tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_cross_from_headline/tuned_gains.rejected.yaml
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
  tune_cross: true
  law: sat
  mode: reverse
  monitor: 0
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 58
  loss_start: 0.6158065795898438
  loss_best: 0.595106840133667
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
  wall_s: 549.2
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
          rms_late_mm: {mean: 4.090054719881664, p50: 3.927154466509819, p95: 6.5467321779578915, p99: 8.14372302033007}
          tilt_deg: {p95: 10.071274948120116, max: 16.60201072692871}
          chatter: [0.062483259112923406, 0.10020440214429982, 0.012831173951781238]
          sat_frac: {mean: 0.02498375654249685, max: 0.5329868197441101}
          margin_min: [0.5144279599189758, 2.762723922729492, 0.7012234926223755]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.06248325854539871, 0.10020439326763153, 0.012831173837184906]
            sat_frac: 0.024983756244182587
            max_tilt_deg: 16.60201072692871
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.156713485936052, p50: 8.736764080822468, p95: 14.3020783085376, p99: 15.706771723926066}
          tilt_deg: {p95: 10.174846744537353, max: 16.64288902282715}
          chatter: [0.06432604191650171, 0.14098466296854895, 0.010251577743474627]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011761426925659, 1.3140945434570312, 0.20025789737701416]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 4.110555193165055, p50: 3.941863775253296, p95: 6.57253940589726, p99: 8.178663300350308}
          tilt_deg: {p95: 10.070042276382447, max: 16.60167121887207}
          chatter: [0.06233331783369067, 0.10160944977542385, 0.012867323112914164]
          sat_frac: {mean: 0.02499781341794005, max: 0.5325869917869568}
          margin_min: [0.5143119096755981, 2.7676963806152344, 0.7087624073028564]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604789733887, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.64288902282715
          tuned:
            chatter: [0.06233331561088562, 0.10160945355892181, 0.01286732405424118]
            sat_frac: 0.024997811764478683
            max_tilt_deg: 16.60167121887207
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
          rms_late_mm: {mean: 363.42273897025734, p50: 363.40200901031494, p95: 364.1242355108261, p99: 364.1700676083565}
          tilt_deg: {p95: 7.3236943006515505, max: 7.642310619354248}
          chatter: [0.022881144564962597, 0.021757567976237624, 0.005270072282655747]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.8426793813705444, 25.09197998046875, 2.1083414554595947]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.022881144657731056, 0.021757567301392555, 0.005270072259008884]
            sat_frac: 0.0
            max_tilt_deg: 7.642310619354248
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
          rms_late_mm: {mean: 363.43295621918514, p50: 363.41117322444916, p95: 364.14063423871994, p99: 364.1888830065727}
          tilt_deg: {p95: 7.3111272096633915, max: 7.62957239151001}
          chatter: [0.022639250099018682, 0.021516607324883807, 0.0052515726047204225]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.8425318598747253, 25.154129028320312, 2.1096317768096924]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.02263925038278103, 0.021516606211662292, 0.0052515724673867226]
            sat_frac: 0.0
            max_tilt_deg: 7.62957239151001
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.650832459852888, p50: 11.3451830111444, p95: 16.748073976486918, p99: 19.448270816355944}
          tilt_deg: {p95: 12.632909393310547, max: 31.90269660949707}
          chatter: [12.683481332486268, 12.7344003152595, 1.3247465836623358]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.2480316162109375, -119.4359130859375, -3.7165141105651855]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 106
          divergence_ci95: [0.1741797850792416, 0.24424617725838504]
          rms_late_mm: {mean: 9.13017458486568, p50: 8.747374173253775, p95: 14.131235890090466, p99: 16.559880413115025}
          tilt_deg: {p95: 12.178353309631348, max: 63.477935791015625}
          chatter: [11.931127508285597, 12.401535890372516, 2.424385075058256]
          sat_frac: {mean: 0.026778451155577535, max: 0.3554578125476837}
          margin_min: [-19.10592269897461, -367.3252258300781, -6.384316444396973]
          bounds_hold: 0.0
        paired:
          flights: 366
          paper:
            chatter: [12.75322437286377, 12.805181503295898, 1.3334121704101562]
            sat_frac: 0.01620444655418396
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [11.695080757141113, 12.202174186706543, 2.396317958831787]
            sat_frac: 0.01753287762403488
            max_tilt_deg: 63.477935791015625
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
          diverged: 125
          divergence_ci95: [0.20892639374788471, 0.2831656133603092]
          rms_late_mm: {mean: 9.203425552022166, p50: 8.645791560411453, p95: 14.18191259726882, p99: 18.402294442057606}
          tilt_deg: {p95: 12.031811714172363, max: 17.214256286621094}
          chatter: [11.313320940471126, 11.680921897099616, 2.4117071916582664]
          sat_frac: {mean: 0.024819012866078728, max: 0.36425429582595825}
          margin_min: [-4.93832540512085, -50.671653747558594, -6.147493362426758]
          bounds_hold: 0.0
        paired:
          flights: 333
          paper:
            chatter: [11.86354923248291, 11.965048789978027, 1.3168785572052002]
            sat_frac: 0.013731444254517555
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [11.025185585021973, 11.417452812194824, 2.3688864707946777]
            sat_frac: 0.014216534793376923
            max_tilt_deg: 17.214256286621094
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.60 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.97x, 0.74x, 1.27x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.64 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.69x, 0.62x, 1.84x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 106 vs paper 134 of 512}
    'scenario3: tilt': {passed: false, detail: 'max 63.48 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.92x, 0.95x, 1.80x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0175 vs paper 0.0162 + 0.02}
  gate_passed: false
