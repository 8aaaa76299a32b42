k: [2.010660409927368, 6.8771843910217285, 18.828611373901367, 10.100374221801758, 2.578143358230591,
  3.326812744140625]
l: [1.1645818948745728, 22.40380859375, 2.634385824203491]
Ld: [3.023925542831421, 6.80837345123291, 1.551467776298523, 3.0953478813171387, 6.596141338348389, 5.668612957000732]
a:
- [1.054297924041748, 1.3123581409454346]
- [29.886085510253906, 12.606449127197266]
- [109.85067749023438, 24.463947296142578]
- [675.0860595703125, 64.1960678100586]
- [1.1074299812316895, 1.2897331714630127]
- [37.234161376953125, 9.298001289367676]
eps: 0.37123584747314453
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T12:59:54+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning/tuned_gains.yaml
  airframe: null
  seeds: 8
  seed: 0
  horizon: 50.0
  settle: 10.0
  dt: 0.001
  lr: 0.02
  optimizer: adam
  clip: 1.0
  regrow: 1.19
  objective: mean+cvar
  alpha: 0.25
  combine: log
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
  tune_dlead: false
  law: sat
  mode: reverse
  monitor: 32
  resample: false
  validate: 512
  validate_horizon: 50.0
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 20
  best_step: 19
  loss_start: 0.41688382625579834
  loss_best: -0.024969300255179405
  monitor_flights: [1610612736, 1610612768]
  monitor_loss_start: 0.403184711933136
  monitor_loss_best: 0.05828170105814934
  uncertainty:
    scenario1: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,38',
      W6: 'uniform:10,30'}
    scenario2: {m: 'uniform:10%', I: 'uniform:10%', lag_pole: 'uniform:10,40'}
    scenario3: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,38',
      W6: 'uniform:10,30', lag_pole: 'uniform:10,40', thrust_max: 'uniform:10%', noise_scale: 'uniform:0.5,2'}
  late_window_s: {scenario1: 10.0, scenario2: 0.0, scenario3: 10.0}
  validation_uncertainty:
    scenario1: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:20,40',
      W6: 'uniform:10,30'}
    scenario2: {m: 'uniform:10%', I: 'uniform:10%', lag_pole: 'uniform:10,40'}
    scenario3: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:20,40',
      W6: 'uniform:10,30', lag_pole: 'uniform:10,40', thrust_max: 'uniform:10%', noise_scale: 'uniform:0.5,2'}
  cost:
    w_psi: 1.0
    w_u: 0.0
    cap: 10.0
    objective: mean+cvar
    alpha: 0.25
    combine: log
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
  wall_s: 378.9
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 6.808554426243063, p50: 6.6004188265651464, p95: 10.403659148141742, p99: 12.260325457900755}
          tilt_deg: {p95: 13.86846213340759, max: 21.696142196655273}
          heading_deg: {p50: 0.2520795166492462, p95: 0.4522770941257477}
          chatter: [0.07518251972214784, 0.11450568027066765, 0.006596039675969223]
          sat_frac: {mean: 0.02963040195635358, max: 0.5412917137145996}
          margin_min: [0.4025743007659912, 0.9458904266357422, 0.1712350845336914]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 2.5667483231472943, p50: 2.4084235774353147, p95: 4.724600468762218, p99: 5.7960377307608715}
          tilt_deg: {p95: 13.980979633331298, max: 21.858781814575195}
          heading_deg: {p50: 0.10582881793379784, p95: 0.1882781967520714}
          chatter: [0.10678819120221306, 0.13999527709529502, 0.010233506121039682]
          sat_frac: {mean: 0.02998970513203858, max: 0.541491687297821}
          margin_min: [0.5968071818351746, 0.5435695648193359, 0.8314977884292603]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07518251985311508, 0.11450567841529846, 0.006596039980649948]
            sat_frac: 0.029630402103066444
            max_tilt_deg: 21.696142196655273
          tuned:
            chatter: [0.10678818821907043, 0.139995276927948, 0.010233506560325623]
            sat_frac: 0.029989704489707947
            max_tilt_deg: 21.858781814575195
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 6.872530830150936, p50: 6.62655639462173, p95: 10.47927727922797, p99: 12.31467341072857}
          tilt_deg: {p95: 13.865374231338498, max: 21.699811935424805}
          heading_deg: {p50: 0.2545321434736252, p95: 0.46610046923160553}
          chatter: [0.07559885567752644, 0.11740612859284738, 0.006697518777400546]
          sat_frac: {mean: 0.029549949355185845, max: 0.5398920178413391}
          margin_min: [0.40363627672195435, 1.1021537780761719, 0.18914484977722168]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 2.5723216261894777, p50: 2.4181564804166555, p95: 4.728860058821737, p99: 5.803801105357706}
          tilt_deg: {p95: 13.979200839996338, max: 21.8590030670166}
          heading_deg: {p50: 0.10625632852315903, p95: 0.19084499701857566}
          chatter: [0.10673152947856579, 0.14074079955753405, 0.010255279278680973]
          sat_frac: {mean: 0.029999078193810647, max: 0.541491687297821}
          margin_min: [0.5975245833396912, 0.599639892578125, 0.8442463874816895]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07559885084629059, 0.11740612983703613, 0.0066975187510252]
            sat_frac: 0.02954994887113571
            max_tilt_deg: 21.699811935424805
          tuned:
            chatter: [0.10673152655363083, 0.1407407969236374, 0.010255279019474983]
            sat_frac: 0.029999077320098877
            max_tilt_deg: 21.8590030670166
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario2:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 292.473474284634, p50: 292.40134358406067, p95: 293.9447283744812, p99: 294.0367677807808}
          tilt_deg: {p95: 5.93965744972229, max: 6.021259784698486}
          heading_deg: {p50: 5.05886173248291, p95: 5.059924530982971}
          chatter: [0.01666013644717168, 0.01751294195491937, 0.0014354549639392644]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9488710761070251, 18.111759185791016, 1.9476559162139893]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 261.9950043153949, p50: 261.9754821062088, p95: 262.27356642484665, p99: 262.2950193285942}
          tilt_deg: {p95: 6.721755075454712, max: 6.958400726318359}
          heading_deg: {p50: 4.367438554763794, p95: 4.368058919906616}
          chatter: [0.011846423793031136, 0.012595468126164633, 0.0027035921757487813]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.1399986743927002, 19.10428237915039, 2.2531650066375732]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.016660137102007866, 0.017512941733002663, 0.001435454934835434]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.011846423149108887, 0.012595469132065773, 0.0027035921812057495]
            sat_frac: 0.0
            max_tilt_deg: 6.958400726318359
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 292.4761591712013, p50: 292.40328073501587, p95: 293.962687253952, p99: 294.05266284942627}
          tilt_deg: {p95: 5.927849984169006, max: 6.009801864624023}
          heading_deg: {p50: 5.058864116668701, p95: 5.0599250316619875}
          chatter: [0.016470192267661332, 0.017326804454569356, 0.0014330040776258102]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9493162035942078, 18.11251449584961, 1.9484037160873413]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 261.998018133454, p50: 261.9784027338028, p95: 262.2779443860054, p99: 262.2999107837677}
          tilt_deg: {p95: 6.714187335968018, max: 6.951104164123535}
          heading_deg: {p50: 4.367441177368164, p95: 4.3680626392364506}
          chatter: [0.011796399101513089, 0.012490716531829094, 0.0027021557789339568]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.1400094032287598, 19.022720336914062, 2.252225637435913]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.01647019200026989, 0.017326803877949715, 0.0014330040430650115]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.01179639995098114, 0.012490715831518173, 0.002702155616134405]
            sat_frac: 0.0
            max_tilt_deg: 6.951104164123535
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 154
          divergence_ci95: [0.2626619417224134, 0.34186771266717264]
          rms_late_mm: {mean: 10.282148754057687, p50: 10.045941919088364, p95: 14.699223265051835, p99: 16.814074739813805}
          tilt_deg: {p95: 16.028123378753662, max: 22.81749725341797}
          heading_deg: {p50: 0.2507464289665222, p95: 0.47197046279907223}
          chatter: [12.707337166343986, 12.714971346562136, 1.3143783899325898]
          sat_frac: {mean: 0.01989546231360483, max: 0.22975404560565948}
          margin_min: [-1.0379204750061035, -51.28668212890625, -3.516057014465332]
          bounds_hold: 0.06424581005586592
        tuned:
          flights: 512
          diverged: 67
          divergence_ci95: [0.10437583733165495, 0.16284087521375457]
          rms_late_mm: {mean: 9.165979241638372, p50: 8.770627900958061, p95: 13.250431790947912, p99: 22.334214076399817}
          tilt_deg: {p95: 16.976152801513667, max: 67.16375732421875}
          heading_deg: {p50: 0.222647562623024, p95: 44.945891571044534}
          chatter: [18.57628968270977, 19.58320709292808, 2.2318243917454494]
          sat_frac: {mean: 0.04493708012052001, max: 0.5896820425987244}
          margin_min: [-28.502676010131836, -1821.6900634765625, -5.840444564819336]
          bounds_hold: 0.038202247191011236
        paired:
          flights: 357
          paper:
            chatter: [12.684541702270508, 12.69016170501709, 1.3120933771133423]
            sat_frac: 0.019626326858997345
            max_tilt_deg: 22.81749725341797
          tuned:
            chatter: [18.223766326904297, 19.234790802001953, 1.9087272882461548]
            sat_frac: 0.023941991850733757
            max_tilt_deg: 29.797224044799805
          tilted: {limit_deg: 25.0, paper: 0, tuned: 2, only_paper: 0, only_tuned: 2}
      tanh:
        paper:
          flights: 512
          diverged: 182
          divergence_ci95: [0.3152250946767785, 0.3978650467431173]
          rms_late_mm: {mean: 10.310575049934965, p50: 10.187522042542696, p95: 15.195731958374385, p99: 17.339636664837595}
          tilt_deg: {p95: 16.350573730468753, max: 39.31473922729492}
          heading_deg: {p50: 0.24755559861660004, p95: 0.4941878095269203}
          chatter: [11.880246669595891, 11.94062498844031, 1.3032689249876774]
          sat_frac: {mean: 0.01792489988138462, max: 0.23695260286331177}
          margin_min: [-7.1129045486450195, -679.8536987304688, -4.061127662658691]
          bounds_hold: 0.09090909090909091
        tuned:
          flights: 512
          diverged: 88
          divergence_ci95: [0.1416699767878696, 0.2069671010302722]
          rms_late_mm: {mean: 9.19508569948551, p50: 8.819593582302332, p95: 13.290402013808487, p99: 25.845465473830576}
          tilt_deg: {p95: 17.202250671386707, max: 50.109535217285156}
          heading_deg: {p50: 0.21419307589530945, p95: 51.52107963562003}
          chatter: [18.166537960745252, 19.044538876920377, 2.231451527268257]
          sat_frac: {mean: 0.04379690101553212, max: 0.5900819897651672}
          margin_min: [-8.65954875946045, -191.17437744140625, -5.500804901123047]
          bounds_hold: 0.05660377358490566
        paired:
          flights: 329
          paper:
            chatter: [11.887953758239746, 11.950263977050781, 1.304301142692566]
            sat_frac: 0.017976343631744385
            max_tilt_deg: 39.31473922729492
          tuned:
            chatter: [17.75299835205078, 18.654199600219727, 1.874006748199463]
            sat_frac: 0.021868571639060974
            max_tilt_deg: 29.740198135375977
          tilted: {limit_deg: 25.0, paper: 1, tuned: 1, only_paper: 1, only_tuned: 1}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 21.86 vs 21.70 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.42x, 1.22x, 1.55x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 6.96 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.71x, 0.72x, 1.88x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 67 vs paper 154 of 512}
    'scenario3: tilt': {passed: true, detail: '2 flights past 25 deg vs the paper''s 0 (only tuned 2,
        only paper 0: sign test p = 0.25, fails at <= 0.05); largest 29.80 vs 22.82 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.44x, 1.52x, 1.45x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0239 vs paper 0.0196 + 0.02}
  gate_passed: true
