k: [2.0656898021698, 7.284650802612305, 16.822603225708008, 9.701430320739746, 2.1589906215667725, 2.75985050201416]
l: [1.2354044914245605, 21.83470916748047, 2.234983444213867]
Ld: [3.241908550262451, 5.832352638244629, 1.5692667961120605, 3.126824140548706, 6.503708839416504, 4.691708564758301]
a:
- [0.904285728931427, 1.2090821266174316]
- [32.707786560058594, 12.980317115783691]
- [98.18424987792969, 25.66486358642578]
- [625.565673828125, 70.54412841796875]
- [1.0024231672286987, 1.35332453250885]
- [37.117828369140625, 8.09882640838623]
eps: 0.41604673862457275
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T13:17:27+00:00'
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
  resample: true
  validate: 512
  validate_horizon: 50.0
  gate_scenario: []
  train_flights: [1073741824, 1073741984]
  validation_flights: [0, 512]
  steps: 20
  best_step: 10
  loss_start: 0.41688382625579834
  loss_best: 0.2252654731273651
  monitor_flights: [1610612736, 1610612768]
  monitor_loss_start: 0.403184711933136
  monitor_loss_best: 0.20162241160869598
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
  wall_s: 440.1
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
          rms_late_mm: {mean: 3.174948385776588, p50: 2.990475040860474, p95: 5.834985640831292, p99: 7.326596984639762}
          tilt_deg: {p95: 14.170748853683472, max: 21.728116989135742}
          heading_deg: {p50: 0.15593119710683823, p95: 0.2812161549925804}
          chatter: [0.08862732774286997, 0.12399545616062824, 0.010117689132130181]
          sat_frac: {mean: 0.02998345630868471, max: 0.5388922095298767}
          margin_min: [0.6664168834686279, 0.82965087890625, 0.4187045097351074]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07518251985311508, 0.11450567841529846, 0.006596039980649948]
            sat_frac: 0.029630402103066444
            max_tilt_deg: 21.696142196655273
          tuned:
            chatter: [0.08862732350826263, 0.12399546056985855, 0.010117689147591591]
            sat_frac: 0.029983455315232277
            max_tilt_deg: 21.728116989135742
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
          rms_late_mm: {mean: 3.1827947518650035, p50: 3.0024765292182565, p95: 5.848823953419924, p99: 7.340229689143597}
          tilt_deg: {p95: 14.166031646728516, max: 21.724868774414062}
          heading_deg: {p50: 0.15663407742977142, p95: 0.28474301695823667}
          chatter: [0.08857234269817127, 0.12482036257279105, 0.01014146512170555]
          sat_frac: {mean: 0.029990876614988338, max: 0.5386922359466553}
          margin_min: [0.6670042276382446, 0.9016075134277344, 0.4319406747817993]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07559885084629059, 0.11740612983703613, 0.0066975187510252]
            sat_frac: 0.02954994887113571
            max_tilt_deg: 21.699811935424805
          tuned:
            chatter: [0.08857233822345734, 0.12482036650180817, 0.010141465812921524]
            sat_frac: 0.029990877956151962
            max_tilt_deg: 21.724868774414062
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
          rms_late_mm: {mean: 268.3457774692215, p50: 268.32135021686554, p95: 268.69169920682907, p99: 268.7145671248436}
          tilt_deg: {p95: 6.79708776473999, max: 6.9069719314575195}
          heading_deg: {p50: 4.496722936630249, p95: 4.4975600957870485}
          chatter: [0.01100521227090212, 0.011272832825852674, 0.002593407302356354]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.215995192527771, 19.947507858276367, 1.9702991247177124]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.016660137102007866, 0.017512941733002663, 0.001435454934835434]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.011005213484168053, 0.011272832751274109, 0.0025934074074029922]
            sat_frac: 0.0
            max_tilt_deg: 6.9069719314575195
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
          rms_late_mm: {mean: 268.3480217237957, p50: 268.32370460033417, p95: 268.6952084302902, p99: 268.71849566698074}
          tilt_deg: {p95: 6.788105034828186, max: 6.896313667297363}
          heading_deg: {p50: 4.496726036071777, p95: 4.497565221786499}
          chatter: [0.010952306356557528, 0.01117752943355299, 0.002592237870885583]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2159931659698486, 19.950376510620117, 1.969590663909912]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.01647019200026989, 0.017326803877949715, 0.0014330040430650115]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.010952306911349297, 0.011177528649568558, 0.002592237899079919]
            sat_frac: 0.0
            max_tilt_deg: 6.896313667297363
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
          diverged: 46
          divergence_ci95: [0.06803288679144388, 0.11776346048123336]
          rms_late_mm: {mean: 9.875048805815627, p50: 9.491471573710442, p95: 14.004874741658568, p99: 19.42103486508135}
          tilt_deg: {p95: 16.769501209259033, max: 73.42528533935547}
          heading_deg: {p50: 0.23471643030643463, p95: 21.30053424835205}
          chatter: [15.461330848702033, 16.306713794945647, 1.79784513632627]
          sat_frac: {mean: 0.03349802160108849, max: 0.5916816592216492}
          margin_min: [-74.53007507324219, -30707.876953125, -15.020576477050781]
          bounds_hold: 0.045064377682403435
        paired:
          flights: 357
          paper:
            chatter: [12.722151756286621, 12.727697372436523, 1.3159682750701904]
            sat_frac: 0.019324425607919693
            max_tilt_deg: 22.81749725341797
          tuned:
            chatter: [14.985185623168945, 15.746471405029297, 1.500209093093872]
            sat_frac: 0.014785838313400745
            max_tilt_deg: 31.99591827392578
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
          diverged: 55
          divergence_ci95: [0.08346452814467002, 0.13722626138774963]
          rms_late_mm: {mean: 9.927015781659364, p50: 9.477723389863968, p95: 14.077765494585037, p99: 25.51334448158739}
          tilt_deg: {p95: 16.810853576660154, max: 64.30567932128906}
          heading_deg: {p50: 0.2311609834432602, p95: 21.154398345947126}
          chatter: [15.235418645245241, 15.930262518659463, 1.7924875086193794]
          sat_frac: {mean: 0.033143043298705044, max: 0.5914816856384277}
          margin_min: [-23.50440788269043, -439.2740783691406, -5.589521408081055]
          bounds_hold: 0.0525164113785558
        paired:
          flights: 330
          paper:
            chatter: [11.880247116088867, 11.940625190734863, 1.3032689094543457]
            sat_frac: 0.017924899235367775
            max_tilt_deg: 39.31473922729492
          tuned:
            chatter: [14.724308967590332, 15.431859970092773, 1.4775365591049194]
            sat_frac: 0.014121416956186295
            max_tilt_deg: 32.69856643676758
          tilted: {limit_deg: 25.0, paper: 1, tuned: 1, only_paper: 1, only_tuned: 1}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 21.73 vs 21.70 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.18x, 1.08x, 1.53x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 6.91 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.66x, 0.64x, 1.81x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 46 vs paper 154 of 512}
    'scenario3: tilt': {passed: true, detail: '2 flights past 25 deg vs the paper''s 0 (only tuned 2,
        only paper 0: sign test p = 0.25, fails at <= 0.05); largest 32.00 vs 22.82 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.18x, 1.24x, 1.14x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0148 vs paper 0.0193 + 0.02}
  gate_passed: true
