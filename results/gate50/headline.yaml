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
rho_w: 2.0
provenance:
  date: '2026-12-25T12:33:38+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning/tuned_gains.yaml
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
  loss_start: 0.8684725761413574
  loss_best: 0.8684725761413574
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
  wall_s: 21.0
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
          rms_late_mm: {mean: 2.3803628898804163, p50: 2.2353349486365914, p95: 4.210015689022839, p99: 5.092870541848241}
          tilt_deg: {p95: 14.185412454605101, max: 21.591266632080078}
          heading_deg: {p50: 0.1870369017124176, p95: 0.3367343366146087}
          chatter: [0.12900295242434368, 0.1649761977023445, 0.009838660171681113]
          sat_frac: {mean: 0.03003852345409541, max: 0.5436912775039673}
          margin_min: [0.7388908863067627, 3.441802978515625, 0.19622397422790527]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07518251985311508, 0.11450567841529846, 0.006596039980649948]
            sat_frac: 0.029630402103066444
            max_tilt_deg: 21.696142196655273
          tuned:
            chatter: [0.12900295853614807, 0.16497620940208435, 0.00983866024762392]
            sat_frac: 0.03003852255642414
            max_tilt_deg: 21.591266632080078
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
          rms_late_mm: {mean: 2.3846778938150237, p50: 2.2363532334566116, p95: 4.214523336850107, p99: 5.104600000195205}
          tilt_deg: {p95: 14.18505845069885, max: 21.594118118286133}
          heading_deg: {p50: 0.18803371489048004, p95: 0.3438729003071785}
          chatter: [0.12891915150248678, 0.16531194970593788, 0.009854898950834468]
          sat_frac: {mean: 0.0300443817766336, max: 0.5416916608810425}
          margin_min: [0.7395841479301453, 3.506814956665039, 0.20653724670410156]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07559885084629059, 0.11740612983703613, 0.0066975187510252]
            sat_frac: 0.02954994887113571
            max_tilt_deg: 21.699811935424805
          tuned:
            chatter: [0.12891915440559387, 0.16531194746494293, 0.009854898788034916]
            sat_frac: 0.03004438243806362
            max_tilt_deg: 21.594118118286133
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
          rms_late_mm: {mean: 277.8788413852453, p50: 277.8555601835251, p95: 278.18942070007324, p99: 278.21303457021713}
          tilt_deg: {p95: 5.563306593894959, max: 5.698991775512695}
          heading_deg: {p50: 4.711782455444336, p95: 4.712602734565735}
          chatter: [0.013911741702031577, 0.014934592716599582, 0.0019589182172694564]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.3154877424240112, 22.47275733947754, 1.7470722198486328]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.016660137102007866, 0.017512941733002663, 0.001435454934835434]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.01391174178570509, 0.014934592880308628, 0.0019589182920753956]
            sat_frac: 0.0
            max_tilt_deg: 5.698991775512695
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
          rms_late_mm: {mean: 277.87995955441147, p50: 277.85660326480865, p95: 278.19142639636993, p99: 278.2151538133621}
          tilt_deg: {p95: 5.558646154403687, max: 5.69319486618042}
          heading_deg: {p50: 4.7117838859558105, p95: 4.712604022026062}
          chatter: [0.013849104028849979, 0.014866810062812874, 0.0019582914137572516]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.3155003786087036, 22.485382080078125, 1.7468364238739014]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.01647019200026989, 0.017326803877949715, 0.0014330040430650115]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.013849103823304176, 0.014866810292005539, 0.0019582915119826794]
            sat_frac: 0.0
            max_tilt_deg: 5.69319486618042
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
          diverged: 59
          divergence_ci95: [0.0903964723828324, 0.1458029581539172]
          rms_late_mm: {mean: 9.044762005902022, p50: 8.679107762873173, p95: 13.463464938104151, p99: 19.663711637258537}
          tilt_deg: {p95: 17.26624946594238, max: 60.66440963745117}
          heading_deg: {p50: 0.38326919078826904, p95: 50.92117156982416}
          chatter: [22.676628472789233, 23.976910010078885, 1.8919984119354232]
          sat_frac: {mean: 0.0549545720319259, max: 0.5884823203086853}
          margin_min: [-19.29700469970703, -565.2622680664062, -8.479968070983887]
          bounds_hold: 0.011037527593818985
        paired:
          flights: 357
          paper:
            chatter: [12.684541702270508, 12.69016170501709, 1.3120933771133423]
            sat_frac: 0.019626326858997345
            max_tilt_deg: 22.81749725341797
          tuned:
            chatter: [22.352760314941406, 23.700454711914062, 1.5782040357589722]
            sat_frac: 0.03359495848417282
            max_tilt_deg: 26.368661880493164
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
          diverged: 74
          divergence_ci95: [0.11671916196909964, 0.17763767233388728]
          rms_late_mm: {mean: 9.209120127831726, p50: 8.767016232013702, p95: 13.365626242011786, p99: 29.7135672532022}
          tilt_deg: {p95: 18.319290733337397, max: 71.80304718017578}
          heading_deg: {p50: 0.3517021983861923, p95: 52.72250747680659}
          chatter: [21.91955972697637, 23.021104808267392, 1.8754951129220936]
          sat_frac: {mean: 0.05088845243240009, max: 0.5888822078704834}
          margin_min: [-95.53459930419922, -5596.00341796875, -8.051857948303223]
          bounds_hold: 0.01141552511415525
        paired:
          flights: 330
          paper:
            chatter: [11.880247116088867, 11.940625190734863, 1.3032689094543457]
            sat_frac: 0.017924899235367775
            max_tilt_deg: 39.31473922729492
          tuned:
            chatter: [21.476289749145508, 22.629417419433594, 1.5332821607589722]
            sat_frac: 0.028324639424681664
            max_tilt_deg: 26.48296546936035
          tilted: {limit_deg: 25.0, paper: 1, tuned: 1, only_paper: 1, only_tuned: 1}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 21.59 vs 21.70 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.72x, 1.44x, 1.49x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 5.70 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.84x, 0.85x, 1.36x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 59 vs paper 154 of 512}
    'scenario3: tilt': {passed: true, detail: '1 flights past 25 deg vs the paper''s 0 (only tuned 1,
        only paper 0: sign test p = 0.5, fails at <= 0.05); largest 26.37 vs 22.82 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.76x, 1.87x, 1.20x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0336 vs paper 0.0196 + 0.02}
  gate_passed: true
