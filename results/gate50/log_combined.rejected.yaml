k: [1.9749257564544678, 6.783953666687012, 19.924949645996094, 8.960442543029785, 2.669522285461426, 3.3216233253479004]
l: [1.147775411605835, 21.719558715820312, 2.632265329360962]
Ld: [3.59568190574646, 6.547965049743652, 1.5095694065093994, 3.2044739723205566, 6.877876281738281, 5.71028995513916]
a:
- [0.9483623504638672, 1.1963956356048584]
- [30.656461715698242, 13.747139930725098]
- [104.64889526367188, 24.441932678222656]
- [627.4031982421875, 68.25312805175781]
- [1.0463942289352417, 1.320448398590088]
- [38.71974563598633, 8.062485694885254]
eps: 0.36074888706207275
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T12:36:33+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_rho_log/tuned_gains.yaml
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
  loss_start: 0.5843891501426697
  loss_best: 0.5843891501426697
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
  wall_s: 5.4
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
          rms_late_mm: {mean: 2.656328356920312, p50: 2.471411367878318, p95: 5.0085540395230055, p99: 6.146976393647492}
          tilt_deg: {p95: 14.052217626571654, max: 21.822050094604492}
          heading_deg: {p50: 0.10039541497826576, p95: 0.1790823645889759}
          chatter: [0.10382856700016418, 0.1416344476820086, 0.011087499978202686]
          sat_frac: {mean: 0.030048287403928953, max: 0.5390921831130981}
          margin_min: [0.5773729085922241, -0.023036956787109375, 0.829493522644043]
          bounds_hold: 0.998046875
        paired:
          flights: 512
          paper:
            chatter: [0.07518251985311508, 0.11450567841529846, 0.006596039980649948]
            sat_frac: 0.029630402103066444
            max_tilt_deg: 21.696142196655273
          tuned:
            chatter: [0.103828564286232, 0.14163443446159363, 0.011087499558925629]
            sat_frac: 0.03004828840494156
            max_tilt_deg: 21.822050094604492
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
          rms_late_mm: {mean: 2.6624735486393547, p50: 2.4792341282591224, p95: 5.013100919313729, p99: 6.15586151368916}
          tilt_deg: {p95: 14.050268840789794, max: 21.82261085510254}
          heading_deg: {p50: 0.10079723969101906, p95: 0.1819735050201416}
          chatter: [0.10377122672798578, 0.14259518446488073, 0.011115170413177111]
          sat_frac: {mean: 0.030048287247723238, max: 0.5392921566963196}
          margin_min: [0.5781594514846802, 0.0626983642578125, 0.8436291217803955]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07559885084629059, 0.11740612983703613, 0.0066975187510252]
            sat_frac: 0.02954994887113571
            max_tilt_deg: 21.699811935424805
          tuned:
            chatter: [0.10377122461795807, 0.14259518682956696, 0.011115171015262604]
            sat_frac: 0.03004828654229641
            max_tilt_deg: 21.82261085510254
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
          rms_late_mm: {mean: 267.02393393497914, p50: 267.0062929391861, p95: 267.277193069458, p99: 267.2954499721527}
          tilt_deg: {p95: 6.112167477607727, max: 6.366999626159668}
          heading_deg: {p50: 4.403435945510864, p95: 4.403911805152893}
          chatter: [0.010210824572823185, 0.011028952943888726, 0.002820154062646907]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.122041940689087, 18.923120498657227, 2.2534611225128174]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.016660137102007866, 0.017512941733002663, 0.001435454934835434]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.010210824199020863, 0.011028952896595001, 0.0028201541863381863]
            sat_frac: 0.0
            max_tilt_deg: 6.366999626159668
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
          rms_late_mm: {mean: 267.02687109354883, p50: 267.0091241598129, p95: 267.28133857250214, p99: 267.29978144168854}
          tilt_deg: {p95: 6.10460638999939, max: 6.359526634216309}
          heading_deg: {p50: 4.403436899185181, p95: 4.40391435623169}
          chatter: [0.010171183532293071, 0.010933991580714064, 0.0028218090278642194]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.1220566034317017, 18.880970001220703, 2.2525742053985596]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.01647019200026989, 0.017326803877949715, 0.0014330040430650115]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.01017118338495493, 0.010933991521596909, 0.002821809146553278]
            sat_frac: 0.0
            max_tilt_deg: 6.359526634216309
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
          diverged: 63
          divergence_ci95: [0.09736796799206317, 0.1543401035490164]
          rms_late_mm: {mean: 9.277332248995888, p50: 8.960291743278503, p95: 13.469942100346088, p99: 21.02002106606958}
          tilt_deg: {p95: 16.486717605590815, max: 75.3342056274414}
          heading_deg: {p50: 0.21728651225566864, p95: 42.74259033203092}
          chatter: [24.18246886246985, 20.302637575994886, 2.2450941613893995]
          sat_frac: {mean: 0.04169767407303985, max: 0.5902819633483887}
          margin_min: [-376.88592529296875, -1980461.25, -26.103483200073242]
          bounds_hold: 0.042316258351893093
        paired:
          flights: 357
          paper:
            chatter: [12.710617065429688, 12.718202590942383, 1.314786672592163]
            sat_frac: 0.0196369681507349
            max_tilt_deg: 21.21152114868164
          tuned:
            chatter: [25.729473114013672, 20.61015510559082, 1.91943359375]
            sat_frac: 0.021331869065761566
            max_tilt_deg: 75.3342056274414
          tilted: {limit_deg: 25.0, paper: 0, tuned: 1, only_paper: 0, only_tuned: 1}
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
          diverged: 79
          divergence_ci95: [0.12559227091966385, 0.18815036463873552]
          rms_late_mm: {mean: 9.440764778898062, p50: 8.993078023195267, p95: 13.513283804059029, p99: 26.172154694795623}
          tilt_deg: {p95: 16.663535308837883, max: 65.0352554321289}
          heading_deg: {p50: 0.2081262171268463, p95: 49.06407394409178}
          chatter: [16.542941600015478, 17.377271019008365, 2.2439544937351834]
          sat_frac: {mean: 0.04030787368137932, max: 0.5906818509101868}
          margin_min: [-83.04241180419922, -13584.466796875, -16.359237670898438]
          bounds_hold: 0.053117782909930716
        paired:
          flights: 329
          paper:
            chatter: [11.88294792175293, 11.94349193572998, 1.3036903142929077]
            sat_frac: 0.01763720065355301
            max_tilt_deg: 39.31473922729492
          tuned:
            chatter: [16.043027877807617, 16.900545120239258, 1.881364345550537]
            sat_frac: 0.019508561119437218
            max_tilt_deg: 21.659828186035156
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 21.82 vs 21.70 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.38x, 1.24x, 1.68x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: false, detail: hold on 99.80 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 6.37 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.61x, 0.63x, 1.96x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 63 vs paper 154 of 512}
    'scenario3: tilt': {passed: true, detail: '1 flights past 25 deg vs the paper''s 0 (only tuned 1,
        only paper 0: sign test p = 0.5, fails at <= 0.05); largest 75.33 vs 21.21 deg'}
    'scenario3: chattering': {passed: false, detail: 'U2..U4 2.02x, 1.62x, 1.46x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0213 vs paper 0.0196 + 0.02}
  gate_passed: false
