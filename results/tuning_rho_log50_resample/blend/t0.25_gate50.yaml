k: [2.0702953338623047, 7.700447082519531, 16.12082290649414, 11.069925308227539, 1.9428906440734863,
  2.6595163345336914]
l: [1.3070839643478394, 23.53855323791504, 2.119044780731201]
Ld: [3.3566572666168213, 6.1988701820373535, 1.769797921180725, 3.3195548057556152, 7.317409992218018,
  4.162725448608398]
a:
- [0.8469713926315308, 1.2873296737670898]
- [31.952991485595703, 13.368908882141113]
- [107.24797821044922, 24.397737503051758]
- [711.2780151367188, 62.14822769165039]
- [0.9364152550697327, 1.4478437900543213]
- [34.860958099365234, 8.573884963989258]
eps: 0.37803226709365845
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T13:42:14+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_rho_log50_resample/blend/t0.25.yaml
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
  combine: mean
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
  validate_horizon: 50.0
  gate_scenario: []
  train_flights: [1073741824, 1073741826]
  validation_flights: [0, 512]
  steps: 1
  best_step: 0
  loss_start: 0.7895174026489258
  loss_best: 0.7895174026489258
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
    combine: mean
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
  wall_s: 7.4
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
          rms_late_mm: {mean: 2.56656015687895, p50: 2.406955580227077, p95: 4.540721513330936, p99: 5.516970502212644}
          tilt_deg: {p95: 14.208293390274047, max: 21.56596565246582}
          heading_deg: {p50: 0.17814378440380096, p95: 0.3219942033290863}
          chatter: [0.11639471880334895, 0.15161713420820888, 0.009809611108266836]
          sat_frac: {mean: 0.030031884372647255, max: 0.5436912775039673}
          margin_min: [0.7221900820732117, 2.7381248474121094, 0.2507164478302002]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07518251985311508, 0.11450567841529846, 0.006596039980649948]
            sat_frac: 0.029630402103066444
            max_tilt_deg: 21.696142196655273
          tuned:
            chatter: [0.11639472097158432, 0.1516171395778656, 0.009809611365199089]
            sat_frac: 0.030031884089112282
            max_tilt_deg: 21.56596565246582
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
          rms_late_mm: {mean: 2.5714309658724233, p50: 2.4103352334350348, p95: 4.545502201654016, p99: 5.525649287737906}
          tilt_deg: {p95: 14.207460212707518, max: 21.5697078704834}
          heading_deg: {p50: 0.17912060022354126, p95: 0.3280362620949745}
          chatter: [0.1163208633006434, 0.15203002137423027, 0.009826661125771352]
          sat_frac: {mean: 0.030038914092074265, max: 0.5436912775039673}
          margin_min: [0.7228498458862305, 2.8031787872314453, 0.2617990970611572]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07559885084629059, 0.11740612983703613, 0.0066975187510252]
            sat_frac: 0.02954994887113571
            max_tilt_deg: 21.699811935424805
          tuned:
            chatter: [0.11632086336612701, 0.15203002095222473, 0.00982666201889515]
            sat_frac: 0.03003891557455063
            max_tilt_deg: 21.5697078704834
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
          rms_late_mm: {mean: 275.2450522966683, p50: 275.2220928668976, p95: 275.5599409341812, p99: 275.58405220508575}
          tilt_deg: {p95: 5.846626329421997, max: 5.9804301261901855}
          heading_deg: {p50: 4.653803825378418, p95: 4.654627966880798}
          chatter: [0.012738591904053465, 0.013449481179122813, 0.0020726005902815814]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.290293574333191, 22.04020881652832, 1.7969650030136108]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.016660137102007866, 0.017512941733002663, 0.001435454934835434]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.012738591991364956, 0.013449480757117271, 0.0020726006478071213]
            sat_frac: 0.0
            max_tilt_deg: 5.9804301261901855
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
          rms_late_mm: {mean: 275.24642838397995, p50: 275.22343397140503, p95: 275.56248903274536, p99: 275.58647960424423}
          tilt_deg: {p95: 5.841616368293762, max: 5.973208427429199}
          heading_deg: {p50: 4.653803110122681, p95: 4.654628705978394}
          chatter: [0.012677258950134274, 0.01337894115204108, 0.0020718109863082645]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2902770042419434, 22.050230026245117, 1.7965322732925415]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.01647019200026989, 0.017326803877949715, 0.0014330040430650115]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.012677258811891079, 0.01337894145399332, 0.0020718108862638474]
            sat_frac: 0.0
            max_tilt_deg: 5.973208427429199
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
          diverged: 52
          divergence_ci95: [0.07829375610514352, 0.13076555267402867]
          rms_late_mm: {mean: 9.284857861474967, p50: 8.855886291712523, p95: 13.560715457424521, p99: 18.12217818573117}
          tilt_deg: {p95: 17.217089748382556, max: 72.51486206054688}
          heading_deg: {p50: 0.32170529663562775, p95: 46.71593799591053}
          chatter: [20.584498488384746, 21.936333422038867, 1.8631237795819406]
          sat_frac: {mean: 0.04777913953948883, max: 0.5906818509101868}
          margin_min: [-164.51885986328125, -64476.63671875, -21.7863712310791]
          bounds_hold: 0.01956521739130435
        paired:
          flights: 358
          paper:
            chatter: [12.707338333129883, 12.714971542358398, 1.3143783807754517]
            sat_frac: 0.019895460456609726
            max_tilt_deg: 22.81749725341797
          tuned:
            chatter: [20.21759033203125, 21.667478561401367, 1.5485392808914185]
            sat_frac: 0.026266252622008324
            max_tilt_deg: 72.51486206054688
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
          diverged: 63
          divergence_ci95: [0.09736796799206317, 0.1543401035490164]
          rms_late_mm: {mean: 9.352234067221096, p50: 8.96554160863161, p95: 13.29185478389263, p99: 30.483959913253752}
          tilt_deg: {p95: 17.226344299316395, max: 65.13147735595703}
          heading_deg: {p50: 0.3056069314479828, p95: 49.11862869262691}
          chatter: [19.94627302632831, 20.93438134904959, 1.848756613338445]
          sat_frac: {mean: 0.04538246032583293, max: 0.5900819897651672}
          margin_min: [-33.414398193359375, -14482.0302734375, -11.681554794311523]
          bounds_hold: 0.024498886414253896
        paired:
          flights: 330
          paper:
            chatter: [11.880247116088867, 11.940625190734863, 1.3032689094543457]
            sat_frac: 0.017924899235367775
            max_tilt_deg: 39.31473922729492
          tuned:
            chatter: [19.441120147705078, 20.463159561157227, 1.5094268321990967]
            sat_frac: 0.02280331589281559
            max_tilt_deg: 26.883955001831055
          tilted: {limit_deg: 25.0, paper: 1, tuned: 1, only_paper: 1, only_tuned: 1}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 21.57 vs 21.70 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.55x, 1.32x, 1.49x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 5.98 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.76x, 0.77x, 1.44x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 52 vs paper 154 of 512}
    'scenario3: tilt': {passed: true, detail: '2 flights past 25 deg vs the paper''s 0 (only tuned 2,
        only paper 0: sign test p = 0.25, fails at <= 0.05); largest 72.51 vs 22.82 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.59x, 1.70x, 1.18x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0263 vs paper 0.0199 + 0.02}
  gate_passed: true
