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
yaw_yield: 1.0
provenance:
  date: '2026-12-24T20:22:17+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_lead1.25/blend.yaml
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
  loss_start: 0.8656036257743835
  loss_best: 0.8656036257743835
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
  wall_s: 34.4
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.047008956713398, p50: 8.670510724186897, p95: 14.00404144078493, p99: 15.242387196049092}
          tilt_deg: {p95: 10.176102066040038, max: 16.643461227416992}
          heading_deg: {p50: 0.40514735877513885, p95: 0.7247425317764282}
          chatter: [0.06446881750161992, 0.13630452765210066, 0.010110764371347614]
          sat_frac: {mean: 0.024914252828239114, max: 0.5197920799255371}
          margin_min: [0.6013331413269043, 1.1752796173095703, 0.18298053741455078]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.0829693962459714, p50: 2.9444496612995863, p95: 5.13924399856478, p99: 6.052411422133442}
          tilt_deg: {p95: 10.351240968704223, max: 16.6800594329834}
          heading_deg: {p50: 0.298596128821373, p95: 0.5370616763830185}
          chatter: [0.09010006563039497, 0.138330692978343, 0.012010418338832096]
          sat_frac: {mean: 0.025025146089319605, max: 0.529788076877594}
          margin_min: [0.9930419921875, 3.9375457763671875, 0.22546184062957764]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.09010006487369537, 0.13833069801330566, 0.012010418809950352]
            sat_frac: 0.025025146082043648
            max_tilt_deg: 16.6800594329834
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.15671435495824, p50: 8.736762218177319, p95: 14.30207951925695, p99: 15.706766545772552}
          tilt_deg: {p95: 10.17484517097473, max: 16.642900466918945}
          heading_deg: {p50: 0.40896645188331604, p95: 0.7467407643795013}
          chatter: [0.06432604539440945, 0.14098468292650068, 0.010251578702082043]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011763215065002, 1.3140945434570312, 0.20025765895843506]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.0946774181757064, p50: 2.9488037107512355, p95: 5.187252745963633, p99: 6.072426894679664}
          tilt_deg: {p95: 10.348584222793578, max: 16.678586959838867}
          heading_deg: {p50: 0.300518736243248, p95: 0.5483967393636703}
          chatter: [0.09002278993284563, 0.139716876874445, 0.012044622429129959]
          sat_frac: {mean: 0.025047012319191708, max: 0.529788076877594}
          margin_min: [0.9930999875068665, 3.9891700744628906, 0.23800301551818848]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604789733887, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642900466918945
          tuned:
            chatter: [0.09002278745174408, 0.13971687853336334, 0.01204462256282568]
            sat_frac: 0.02504701167345047
            max_tilt_deg: 16.678586959838867
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario2:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.57860836433247, p50: 413.4766012430191, p95: 415.65907150506973, p99: 415.78924536705017}
          tilt_deg: {p95: 5.93965744972229, max: 6.021259784698486}
          heading_deg: {p50: 7.1535961627960205, p95: 7.155098509788513}
          chatter: [0.03332027119176928, 0.03502587787079392, 0.002870909927878529]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9488710761070251, 18.111759185791016, 1.9476559162139893]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 392.9638784029521, p50: 392.9116725921631, p95: 393.51554214954376, p99: 393.6204716563225}
          tilt_deg: {p95: 5.413451242446899, max: 5.496330261230469}
          heading_deg: {p50: 6.662795782089233, p95: 6.663966822624206}
          chatter: [0.02837362624995876, 0.030441417799011106, 0.0038989910499367397]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2953225374221802, 22.485002517700195, 1.8110238313674927]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.028373626992106438, 0.030441418290138245, 0.003898991271853447]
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
          heading_deg: {p50: 7.15359902381897, p95: 7.155099320411682}
          chatter: [0.03294038302919944, 0.034653603037440917, 0.0028660081552516203]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9493162035942078, 18.11251449584961, 1.9484037160873413]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 392.9655040265061, p50: 392.91319251060486, p95: 393.5191869735718, p99: 393.6260858178139}
          tilt_deg: {p95: 5.409671926498413, max: 5.491580486297607}
          heading_deg: {p50: 6.662796974182129, p95: 6.663967251777649}
          chatter: [0.02825616842164891, 0.030307745735626668, 0.0038978831948952575]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2953901290893555, 22.47201919555664, 1.8108429908752441]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.028256166726350784, 0.030307745561003685, 0.003897883230820298]
            sat_frac: 0.0
            max_tilt_deg: 5.491580486297607
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.650832511593032, p50: 11.3451830111444, p95: 16.748073976486918, p99: 19.448270816355944}
          tilt_deg: {p95: 12.632909393310547, max: 31.90269660949707}
          heading_deg: {p50: 0.3737364709377289, p95: 0.7354971468448639}
          chatter: [12.683481284550258, 12.73440035058077, 1.324746581139388]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.2480316162109375, -119.4359130859375, -3.7165141105651855]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 76
          divergence_ci95: [0.12026303896932153, 0.1818481158358304]
          rms_late_mm: {mean: 10.509196271021944, p50: 8.611531928181648, p95: 13.80744413472712, p99: 50.19024871289697}
          tilt_deg: {p95: 13.531590700149536, max: 61.87234115600586}
          heading_deg: {p50: 0.42659299075603485, p95: 57.85348606109619}
          chatter: [20.61786226941905, 21.760054634251727, 1.7746566099311234]
          sat_frac: {mean: 0.05310444623539481, max: 0.544182300567627}
          margin_min: [-51.73070526123047, -12114.4345703125, -14.612541198730469]
          bounds_hold: 0.020642201834862386
        paired:
          flights: 368
          paper:
            chatter: [12.62717342376709, 12.679468154907227, 1.3209707736968994]
            sat_frac: 0.018174251541495323
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [20.203685760498047, 21.341455459594727, 1.5167897939682007]
            sat_frac: 0.0286700539290905
            max_tilt_deg: 37.58501434326172
          tilted: {limit_deg: 25.0, paper: 1, tuned: 1, only_paper: 1, only_tuned: 1}
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742270527041551, p50: 11.338701471686363, p95: 17.116615548729897, p99: 20.873920992016796}
          tilt_deg: {p95: 12.851602554321289, max: 29.088603973388672}
          heading_deg: {p50: 0.36967164278030396, p95: 0.7412658929824829}
          chatter: [11.80602711456612, 11.899327431955646, 1.3088388280435042]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.883020401000977, -173.7308807373047, -3.549250602722168]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 102
          divergence_ci95: [0.16691827849863472, 0.23599904283466194]
          rms_late_mm: {mean: 10.767365189655342, p50: 8.599473163485527, p95: 13.512252178043125, p99: 58.91468349844125}
          tilt_deg: {p95: 13.371337509155271, max: 79.71421813964844}
          heading_deg: {p50: 0.40040886402130127, p95: 62.738440322875874}
          chatter: [21.143641178782392, 24.603988168297743, 1.7525811276784757]
          sat_frac: {mean: 0.04760047178261164, max: 0.5565773844718933}
          margin_min: [-183.27671813964844, -329206.53125, -21.62779998779297]
          bounds_hold: 0.026829268292682926
        paired:
          flights: 339
          paper:
            chatter: [11.796095848083496, 11.891674041748047, 1.308119535446167]
            sat_frac: 0.015866219997406006
            max_tilt_deg: 29.088603973388672
          tuned:
            chatter: [19.123769760131836, 20.06363868713379, 1.450531005859375]
            sat_frac: 0.022648170590400696
            max_tilt_deg: 17.833526611328125
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 16.68 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.40x, 1.01x, 1.19x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 5.50 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.85x, 0.87x, 1.36x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 76 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '1 flights past 25 deg vs the paper''s 1 (only tuned 1,
        only paper 1: sign test p = 0.75, fails at <= 0.05); largest 37.59 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.60x, 1.68x, 1.15x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0287 vs paper 0.0182 + 0.02}
  gate_passed: true
