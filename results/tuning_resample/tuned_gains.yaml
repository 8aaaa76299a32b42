k: [1.8665658235549927, 6.854486465454102, 14.610065460205078, 12.567886352539062, 1.9416837692260742,
  2.6148159503936768]
l: [1.1401631832122803, 25.58094024658203, 2.697772979736328]
Ld: [3.2363948822021484, 3.481095790863037, 2.3344168663024902, 5.141319274902344, 5.839236259460449,
  8.338598251342773]
a:
- [1.093155860900879, 1.4258627891540527]
- [18.900732040405273, 10.298312187194824]
- [61.917274475097656, 18.264755249023438]
- [420.06884765625, 47.49207305908203]
- [1.2310855388641357, 1.561855435371399]
- [30.703289031982422, 7.851467132568359]
eps: 0.35355156660079956
lead: 1.0
cross: 1.0
provenance:
  date: '2026-12-22T16:40:50+00:00'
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
  resample: true
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073742304]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 2.9715583324432373
  loss_best: 1.899721384048462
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
  wall_s: 923.0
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
          rms_late_mm: {mean: 5.180011714855937, p50: 5.028255749493837, p95: 7.969835121184587, p99: 10.30980760231614}
          tilt_deg: {p95: 10.119623374938964, max: 16.67355728149414}
          chatter: [0.050983963687031064, 0.11323404649738222, 0.013051573739176092]
          sat_frac: {mean: 0.02501577480325068, max: 0.5225909352302551}
          margin_min: [0.6711417436599731, 6.833290100097656, 1.0340505838394165]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.050983965396881104, 0.11323404312133789, 0.013051574118435383]
            sat_frac: 0.025015775114297867
            max_tilt_deg: 16.67355728149414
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
          rms_late_mm: {mean: 5.201543635848793, p50: 5.041344789788127, p95: 8.044603513553739, p99: 10.3369964659214}
          tilt_deg: {p95: 10.118419790267943, max: 16.673383712768555}
          chatter: [0.050847286998759955, 0.11567914408806246, 0.013148472924513044]
          sat_frac: {mean: 0.025041545877684257, max: 0.5217912793159485}
          margin_min: [0.670734167098999, 6.977537155151367, 1.0479432344436646]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.050847288221120834, 0.11567914485931396, 0.013148472644388676]
            sat_frac: 0.025041546672582626
            max_tilt_deg: 16.673383712768555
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
          rms_late_mm: {mean: 377.8165742987767, p50: 377.77329981327057, p95: 378.8234278559685, p99: 378.8798362016678}
          tilt_deg: {p95: 6.676127004623413, max: 6.730660915374756}
          chatter: [0.023426595143973827, 0.020621382262106636, 0.004977627550942998]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0895659923553467, 24.313671112060547, 2.5692827701568604]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.023426596075296402, 0.02062138170003891, 0.004977627191692591]
            sat_frac: 0.0
            max_tilt_deg: 6.730660915374756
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
          rms_late_mm: {mean: 377.8247806476429, p50: 377.7809292078018, p95: 378.8360059261322, p99: 378.89464199543}
          tilt_deg: {p95: 6.664391207695007, max: 6.719264030456543}
          chatter: [0.023161720448115375, 0.020340480397862848, 0.00497422453645413]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0894588232040405, 24.303863525390625, 2.5698955059051514]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.023161720484495163, 0.020340481773018837, 0.004974224604666233]
            sat_frac: 0.0
            max_tilt_deg: 6.719264030456543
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
          diverged: 84
          divergence_ci95: [0.13450830634082706, 0.19862013047298477]
          rms_late_mm: {mean: 10.203303311185511, p50: 9.790662676095963, p95: 15.343123814091083, p99: 20.929485466331293}
          tilt_deg: {p95: 11.823263216018676, max: 16.8601016998291}
          chatter: [11.929328451646823, 13.304740142599444, 1.9684249762898294]
          sat_frac: {mean: 0.028556801544101996, max: 0.35385847091674805}
          margin_min: [-0.801131010055542, -20.477893829345703, -5.062788486480713]
          bounds_hold: 0.13317757009345793
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734399795532227, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [11.617990493774414, 13.015176773071289, 1.937880039215088]
            sat_frac: 0.01897442154586315
            max_tilt_deg: 16.8601016998291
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
          diverged: 98
          divergence_ci95: [0.1596771615064055, 0.22773151882256118]
          rms_late_mm: {mean: 10.16714359894575, p50: 9.779022540897131, p95: 15.228945342823861, p99: 20.596158709377058}
          tilt_deg: {p95: 12.325718307495109, max: 31.628786087036133}
          chatter: [11.326375153905527, 12.419866610264432, 1.9509474527144777]
          sat_frac: {mean: 0.02575684690641032, max: 0.3598560690879822}
          margin_min: [-4.4954633712768555, -161.58880615234375, -5.605799674987793]
          bounds_hold: 0.178743961352657
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.89932632446289, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [11.059032440185547, 12.137417793273926, 1.9166021347045898]
            sat_frac: 0.016061611473560333
            max_tilt_deg: 31.628786087036133
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.67 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.79x, 0.83x, 1.29x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 6.73 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.70x, 0.59x, 1.73x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 84 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 16.86 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.92x, 1.02x, 1.46x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0190 vs paper 0.0182 + 0.02}
  gate_passed: true
