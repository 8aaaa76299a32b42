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
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
provenance:
  date: '2026-12-25T00:15:01+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning/blend.yaml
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
  loss_start: 0.8698737621307373
  loss_best: 0.8698737621307373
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
  wall_s: 11.5
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.047008986726723, p50: 8.670508861541748, p95: 14.004043117165562, p99: 15.242387913167477}
          tilt_deg: {p95: 10.176102066040038, max: 16.64346694946289}
          heading_deg: {p50: 0.40514735877513885, p95: 0.7247425317764282}
          chatter: [0.06446881524607306, 0.13630452758661704, 0.010110765052559145]
          sat_frac: {mean: 0.024914252828239114, max: 0.5197920799255371}
          margin_min: [0.6013331413269043, 1.1752796173095703, 0.18298053741455078]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.092933740049375, p50: 2.953487099148333, p95: 5.153884971514344, p99: 6.074695750139651}
          tilt_deg: {p95: 10.371674871444702, max: 16.714780807495117}
          heading_deg: {p50: 0.29859118163585663, p95: 0.5370525002479553}
          chatter: [0.09039817105804104, 0.13538790343591245, 0.012028326736981398]
          sat_frac: {mean: 0.025037641180460923, max: 0.529788076877594}
          margin_min: [0.9932950735092163, 4.069812774658203, 0.22619593143463135]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.64346694946289
          tuned:
            chatter: [0.09039817750453949, 0.13538789749145508, 0.012028327211737633]
            sat_frac: 0.02503764070570469
            max_tilt_deg: 16.714780807495117
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.156713322227006, p50: 8.736761752516031, p95: 14.3020783085376, p99: 15.706775039434431}
          tilt_deg: {p95: 10.174850702285765, max: 16.64289665222168}
          heading_deg: {p50: 0.40896645188331604, p95: 0.7467407643795013}
          chatter: [0.06432604952715337, 0.14098466104769614, 0.01025157779622532]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011763215065002, 1.314096450805664, 0.20025765895843506]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.1042727941894555, p50: 2.9597932007163763, p95: 5.19976255018264, p99: 6.096906280145047}
          tilt_deg: {p95: 10.368968963623045, max: 16.71312141418457}
          heading_deg: {p50: 0.30050866305828094, p95: 0.5483409643173217}
          chatter: [0.09031137388228672, 0.13625674769718898, 0.012062058763149253]
          sat_frac: {mean: 0.025027488942214404, max: 0.5293882489204407}
          margin_min: [0.9933177828788757, 4.138086318969727, 0.2359621524810791]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604789733887, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.64289665222168
          tuned:
            chatter: [0.09031137079000473, 0.13625675439834595, 0.01206205878406763]
            sat_frac: 0.02502749115228653
            max_tilt_deg: 16.71312141418457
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
          rms_late_mm: {mean: 392.9633113439195, p50: 392.91104674339294, p95: 393.5149744153023, p99: 393.6198291182518}
          tilt_deg: {p95: 5.451335859298706, max: 5.545029640197754}
          heading_deg: {p50: 6.6627888679504395, p95: 6.663959336280823}
          chatter: [0.029460468736942858, 0.031334616665844806, 0.0039095682486731675]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2942564487457275, 22.916831970214844, 1.8163126707077026]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.029460469260811806, 0.031334616243839264, 0.003909568302333355]
            sat_frac: 0.0
            max_tilt_deg: 5.545029640197754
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
          rms_late_mm: {mean: 392.9649228230119, p50: 392.9126411676407, p95: 393.5186102986336, p99: 393.6255067586899}
          tilt_deg: {p95: 5.447278428077698, max: 5.540029048919678}
          heading_deg: {p50: 6.6627888679504395, p95: 6.663961458206177}
          chatter: [0.02931975675164722, 0.031180257567029912, 0.003908226680778171]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2943300008773804, 22.915756225585938, 1.8157886266708374]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.029319755733013153, 0.031180255115032196, 0.003908226266503334]
            sat_frac: 0.0
            max_tilt_deg: 5.540029048919678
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
          diverged: 45
          divergence_ci95: [0.06633416349299745, 0.11558502352859731]
          rms_late_mm: {mean: 11.28137029500028, p50: 8.793836459517479, p95: 14.223027508705854, p99: 56.55380584299541}
          tilt_deg: {p95: 14.365765285491943, max: 72.31620788574219}
          heading_deg: {p50: 0.4649181365966797, p95: 66.85214538574218}
          chatter: [26.999610420978556, 26.715739740294104, 1.8423088527338407]
          sat_frac: {mean: 0.06029365528215369, max: 0.5493802428245544}
          margin_min: [-187.88523864746094, -409555.65625, -23.955963134765625]
          bounds_hold: 0.021413276231263382
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734399795532227, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [23.108388900756836, 24.44249153137207, 1.5395934581756592]
            sat_frac: 0.031559862196445465
            max_tilt_deg: 59.30934143066406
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
          diverged: 56
          divergence_ci95: [0.08519361224096211, 0.13937433754254003]
          rms_late_mm: {mean: 10.898684045777804, p50: 8.815550245344639, p95: 13.833307661116123, p99: 42.99445692449806}
          tilt_deg: {p95: 13.370762825012207, max: 76.47832489013672}
          heading_deg: {p50: 0.4314756989479065, p95: 66.45152282714844}
          chatter: [22.828087057983666, 24.152943502392684, 1.817542791758713]
          sat_frac: {mean: 0.05276661231223363, max: 0.5657736659049988}
          margin_min: [-88.65436553955078, -48961.90625, -14.490936279296875]
          bounds_hold: 0.02412280701754386
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.899327278137207, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.088603973388672
          tuned:
            chatter: [22.073823928833008, 23.18916130065918, 1.472536325454712]
            sat_frac: 0.024494599550962448
            max_tilt_deg: 17.55167007446289
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 16.71 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.40x, 0.99x, 1.19x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 5.55 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.88x, 0.89x, 1.36x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 45 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '1 flights past 25 deg vs the paper''s 1 (only tuned 1,
        only paper 1: sign test p = 0.75, fails at <= 0.05); largest 59.31 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.82x, 1.92x, 1.16x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0316 vs paper 0.0182 + 0.02}
  gate_passed: true
