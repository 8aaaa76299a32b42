k: [1.8694318532943726, 7.536475658416748, 16.167739868164062, 9.738181114196777, 2.2728092670440674,
  3.1828789710998535]
l: [1.2771568298339844, 20.30185317993164, 2.5236117839813232]
Ld: [4.0664963722229, 6.779289245605469, 2.23232102394104, 2.8898136615753174, 5.6798553466796875, 4.844410419464111]
a:
- [0.9655834436416626, 1.094214916229248]
- [30.129138946533203, 14.199625968933105]
- [94.38874816894531, 25.893756866455078]
- [660.1181030273438, 66.60032653808594]
- [1.230210781097412, 1.2054980993270874]
- [40.90644836425781, 7.244699954986572]
eps: 0.38974761962890625
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
provenance:
  date: '2026-12-25T08:32:11+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: ['m=uniform:25%']
  init: results/tuning/tuned_gains.yaml
  airframe: null
  seeds: 4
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
  law: tanh
  mode: reverse
  monitor: 0
  resample: false
  validate: 128
  gate_scenario: []
  train_flights: [1073741824, 1073741828]
  validation_flights: [0, 128]
  steps: 10
  best_step: 9
  loss_start: 19.33368682861328
  loss_best: 0.6572768688201904
  monitor_flights: [1610612736, 1610612736]
  monitor_loss_start: null
  monitor_loss_best: null
  uncertainty:
    scenario1: {m: 'uniform:25%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,20.5',
      W6: 'uniform:10,30'}
    scenario2: {m: 'uniform:25%', I: 'uniform:10%', lag_pole: 'uniform:10,40'}
    scenario3: {m: 'uniform:25%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,20.5',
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
  wall_s: 90.8
  validation:
    scenario1:
      sat:
        paper:
          flights: 128
          diverged: 1
          divergence_ci95: [0.0013804318928742412, 0.04292625943886061]
          rms_late_mm: {mean: 11.09167600534563, p50: 9.602145291864872, p95: 22.268082946538907, p99: 32.89533704519269}
          tilt_deg: {p95: 18.486688613891587, max: 44.16167449951172}
          heading_deg: {p50: 0.44177377223968506, p95: 0.8393051564693449}
          chatter: [0.244758777261719, 0.49117160685301764, 0.026532296384648074]
          sat_frac: {mean: 0.06029714068295214, max: 0.5613754391670227}
          margin_min: [-3.828437328338623, -42.030250549316406, -2.758856773376465]
          bounds_hold: 0.9763779527559056
        tuned:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 4.191956422801013, p50: 3.8493621395900846, p95: 6.351247522979975, p99: 9.094895729795105}
          tilt_deg: {p95: 10.875049352645874, max: 27.46120834350586}
          heading_deg: {p50: 0.20798274129629135, p95: 0.3913747385144233}
          chatter: [0.11097272655752022, 0.19228667207062244, 0.020075670057849493]
          sat_frac: {mean: 0.06392755406704964, max: 0.5741703510284424}
          margin_min: [0.3417741656303406, -1.8971328735351562, 0.5603736639022827]
          bounds_hold: 0.9609375
        paired:
          flights: 127
          paper:
            chatter: [0.24475876986980438, 0.491171658039093, 0.02653229795396328]
            sat_frac: 0.06029714271426201
            max_tilt_deg: 44.16167449951172
          tuned:
            chatter: [0.11159853637218475, 0.19004137814044952, 0.019964108243584633]
            sat_frac: 0.060983479022979736
            max_tilt_deg: 27.46120834350586
          tilted: {limit_deg: 25.0, paper: 5, tuned: 1, only_paper: 4, only_tuned: 0}
      tanh:
        paper:
          flights: 128
          diverged: 2
          divergence_ci95: [0.004295449710144079, 0.055180976679817195]
          rms_late_mm: {mean: 10.392227317280476, p50: 9.676244109869003, p95: 17.632178030908108, p99: 22.270789835602045}
          tilt_deg: {p95: 13.105378866195679, max: 22.263362884521484}
          heading_deg: {p50: 0.43867479264736176, p95: 0.8219304531812668}
          chatter: [0.16867022979117574, 0.4011960181570242, 0.018996558628887647]
          sat_frac: {mean: 0.05639014176521746, max: 0.5513794422149658}
          margin_min: [-0.30832862854003906, -0.1631927490234375, 0.027988433837890625]
          bounds_hold: 0.9841269841269841
        tuned:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 4.124431730815559, p50: 3.8617351092398167, p95: 6.482189195230602, p99: 7.848018081858754}
          tilt_deg: {p95: 10.875109720230103, max: 16.45729637145996}
          heading_deg: {p50: 0.20897512882947922, p95: 0.397981759905815}
          chatter: [0.09627119801007211, 0.19313599079032429, 0.01877642588078743]
          sat_frac: {mean: 0.0639619153807871, max: 0.5741703510284424}
          margin_min: [0.7197672724723816, -1.7925682067871094, 0.5792863368988037]
          bounds_hold: 0.9609375
        paired:
          flights: 126
          paper:
            chatter: [0.16867025196552277, 0.40119603276252747, 0.018996557220816612]
            sat_frac: 0.05639014020562172
            max_tilt_deg: 22.263362884521484
          tuned:
            chatter: [0.09731472283601761, 0.1892014890909195, 0.01855749450623989]
            sat_frac: 0.0572374202311039
            max_tilt_deg: 16.45729637145996
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario2:
      sat:
        paper:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 414.2761346884072, p50: 414.40534591674805, p95: 418.98892372846603, p99: 419.27580535411835}
          tilt_deg: {p95: 20.97742691040031, max: 29.902151107788086}
          heading_deg: {p50: 7.153963565826416, p95: 7.168144941329956}
          chatter: [0.220769124396611, 0.3886117853689939, 0.025677890387669322]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.07109218835830688, 7.433798789978027, 1.4447104930877686]
          bounds_hold: 1.0
        tuned:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 375.3087017685175, p50: 375.2527981996536, p95: 377.1763414144516, p99: 377.21306443214417}
          tilt_deg: {p95: 6.717122983932494, max: 39.2416877746582}
          heading_deg: {p50: 5.963744878768921, p95: 5.965471243858337}
          chatter: [0.1512601249050931, 0.07121366284263786, 0.013371323675528402]
          sat_frac: {mean: 0.002005447808187455, max: 0.1387445032596588}
          margin_min: [0.056362152099609375, -2.7271804809570312, 1.6537492275238037]
          bounds_hold: 0.9921875
        paired:
          flights: 128
          paper:
            chatter: [0.22076910734176636, 0.3886117935180664, 0.025677889585494995]
            sat_frac: 0.0
            max_tilt_deg: 29.902151107788086
          tuned:
            chatter: [0.1512601375579834, 0.07121366262435913, 0.01337132416665554]
            sat_frac: 0.002005447866395116
            max_tilt_deg: 39.2416877746582
          tilted: {limit_deg: 25.0, paper: 6, tuned: 2, only_paper: 4, only_tuned: 0}
      tanh:
        paper:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 414.2363900318742, p50: 414.41041231155396, p95: 419.2350819706917, p99: 419.53046560287476}
          tilt_deg: {p95: 9.630027794837908, max: 22.51231575012207}
          heading_deg: {p50: 7.153897762298584, p95: 7.155571484565735}
          chatter: [0.1439066061138874, 0.2783611494669458, 0.012497780744524789]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.3373628258705139, 12.803099632263184, 1.7683377265930176]
          bounds_hold: 1.0
        tuned:
          flights: 128
          diverged: 0
          divergence_ci95: [0.0, 0.029136956273508416]
          rms_late_mm: {mean: 375.3017792478204, p50: 375.25777518749237, p95: 377.21860855817795, p99: 377.26350635290146}
          tilt_deg: {p95: 6.7395852327346795, max: 14.814871788024902}
          heading_deg: {p50: 5.963697195053101, p95: 5.965392661094666}
          chatter: [0.07951146271079779, 0.0583989444639883, 0.00938738655531779]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.855629026889801, 13.8060941696167, 2.332002878189087]
          bounds_hold: 1.0
        paired:
          flights: 128
          paper:
            chatter: [0.1439065933227539, 0.27836114168167114, 0.012497780844569206]
            sat_frac: 0.0
            max_tilt_deg: 22.51231575012207
          tuned:
            chatter: [0.07951146364212036, 0.05839894339442253, 0.009387386962771416]
            sat_frac: 0.0
            max_tilt_deg: 14.814871788024902
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario3:
      sat:
        paper:
          flights: 128
          diverged: 58
          divergence_ci95: [0.36950795637281275, 0.5394736332778287]
          rms_late_mm: {mean: 13.322068032409463, p50: 12.18345481902361, p95: 30.308679584413763, p99: 37.04663276672364}
          tilt_deg: {p95: 23.198260974884015, max: 31.805797576904297}
          heading_deg: {p50: 0.4058223366737366, p95: 0.9340948998928065}
          chatter: [12.519693728855678, 12.724018008368356, 1.344007465669087]
          sat_frac: {mean: 0.013531730004719326, max: 0.12155137956142426}
          margin_min: [-1.9786803722381592, -23.38406753540039, -2.9810657501220703]
          bounds_hold: 0.08571428571428572
        tuned:
          flights: 128
          diverged: 27
          divergence_ci95: [0.14921308750498036, 0.2895067153406417]
          rms_late_mm: {mean: 16.720018974311724, p50: 9.501265361905098, p95: 53.873684257268906, p99: 181.82438611984253}
          tilt_deg: {p95: 13.779067039489746, max: 55.444698333740234}
          heading_deg: {p50: 0.28607118129730225, p95: 77.43907165527344}
          chatter: [17.369501963700397, 17.855913487991483, 2.074112578783885]
          sat_frac: {mean: 0.05720088148655573, max: 0.4806077480316162}
          margin_min: [-14.394133567810059, -302.1877136230469, -5.488295555114746]
          bounds_hold: 0.0594059405940594
        paired:
          flights: 66
          paper:
            chatter: [12.325045585632324, 12.495784759521484, 1.3081482648849487]
            sat_frac: 0.013533979654312134
            max_tilt_deg: 31.805797576904297
          tuned:
            chatter: [16.19369125366211, 16.711284637451172, 1.5663036108016968]
            sat_frac: 0.010432190261781216
            max_tilt_deg: 26.023780822753906
          tilted: {limit_deg: 25.0, paper: 1, tuned: 1, only_paper: 1, only_tuned: 1}
      tanh:
        paper:
          flights: 128
          diverged: 60
          divergence_ci95: [0.3844747677270395, 0.5548462920400548]
          rms_late_mm: {mean: 12.662582133677514, p50: 12.26919936016202, p95: 20.646156556904312, p99: 25.58910092338919}
          tilt_deg: {p95: 16.515869522094725, max: 26.640213012695312}
          heading_deg: {p50: 0.3847392797470093, p95: 0.8831913799047469}
          chatter: [12.004582320942598, 12.178135444136228, 1.3798398016130222]
          sat_frac: {mean: 0.01147776171017219, max: 0.1487405002117157}
          margin_min: [-1.2489209175109863, -26.99251937866211, -2.824309825897217]
          bounds_hold: 0.08823529411764706
        tuned:
          flights: 128
          diverged: 30
          divergence_ci95: [0.16939357691207274, 0.31483543110822865]
          rms_late_mm: {mean: 31.94963503676486, p50: 9.764568880200386, p95: 68.79444271326057, p99: 256.22272983193534}
          tilt_deg: {p95: 19.178647899627684, max: 64.88323211669922}
          heading_deg: {p50: 0.2781909555196762, p95: 79.00442390441889}
          chatter: [19.541517593422714, 19.706737090130243, 2.0974791718989003]
          sat_frac: {mean: 0.05862960934981096, max: 0.4802079200744629}
          margin_min: [-128.9228515625, -75377.71875, -23.913368225097656]
          bounds_hold: 0.07142857142857142
        paired:
          flights: 65
          paper:
            chatter: [11.924845695495605, 12.083956718444824, 1.3589681386947632]
            sat_frac: 0.011466181837022305
            max_tilt_deg: 19.821569442749023
          tuned:
            chatter: [16.44879150390625, 16.93288803100586, 1.6166497468948364]
            sat_frac: 0.009024083614349365
            max_tilt_deg: 19.3271427154541
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 1 of 128}
    'scenario1: tilt': {passed: true, detail: '1 flights past 25 deg vs the paper''s 5 (only tuned 0,
        only paper 4: sign test p = 1, fails at <= 0.05); largest 27.46 vs 44.16 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.46x, 0.39x, 0.75x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: false, detail: hold on 96.09 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 128}
    'scenario2: tilt': {passed: true, detail: '2 flights past 25 deg vs the paper''s 6 (only tuned 0,
        only paper 4: sign test p = 1, fails at <= 0.05); largest 39.24 vs 29.90 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.69x, 0.18x, 0.52x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: false, detail: hold on 99.22 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 27 vs paper 58 of 128}
    'scenario3: tilt': {passed: true, detail: '1 flights past 25 deg vs the paper''s 1 (only tuned 1,
        only paper 1: sign test p = 0.75, fails at <= 0.05); largest 26.02 vs 31.81 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.31x, 1.34x, 1.20x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0104 vs paper 0.0135 + 0.02}
  gate_passed: false
