k: [1.8246345520019531, 6.9642229080200195, 15.38666820526123, 12.012140274047852, 1.8146193027496338,
  2.5168495178222656]
l: [1.1556729078292847, 22.477449417114258, 2.512035608291626]
Ld: [4.490361213684082, 7.053706169128418, 2.0498275756835938, 3.2961385250091553, 5.38080358505249, 7.755393028259277]
a:
- [1.0789018869400024, 1.3695714473724365]
- [21.31722640991211, 8.802486419677734]
- [74.70853424072266, 18.489429473876953]
- [493.13232421875, 46.57012939453125]
- [1.354095697402954, 1.6880751848220825]
- [30.468299865722656, 8.808012008666992]
eps: 0.3366581201553345
provenance:
  date: '2026-12-16T23:28:01+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: paper
  airframe: null
  seeds: 8
  seed: 0
  horizon: 50.0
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
  law: sat
  mode: reverse
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 2.126523017883301
  loss_best: 1.7349647283554077
  uncertainty:
    scenario1: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,38',
      W6: 'uniform:10,30'}
    scenario2: {m: 'uniform:10%', I: 'uniform:10%', lag_pole: 'uniform:10,40'}
    scenario3: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,38',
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
  wall_s: 1182.4
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 6.8396784545257105, p50: 6.6437015775591135, p95: 10.45518321916461, p99: 12.477082172408696}
          tilt_deg: {p95: 13.86620841026306, max: 21.6251220703125}
          chatter: [0.07464982813689858, 0.1179053084779298, 0.00685292715434116]
          sat_frac: {mean: 0.037638175356960346, max: 0.7088582515716553}
          margin_min: [0.45976150035858154, 0.5969409942626953, 0.16011953353881836]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 4.40187606454856, p50: 4.261212889105082, p95: 7.190526160411537, p99: 8.656150363385676}
          tilt_deg: {p95: 14.052726364135742, max: 21.580886840820312}
          chatter: [0.07422974909786717, 0.11123844185931375, 0.00877872946239222]
          sat_frac: {mean: 0.037621772570503254, max: 0.7150570154190063}
          margin_min: [0.7198412418365479, 1.3317413330078125, 0.8319796323776245]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07464982569217682, 0.11790531128644943, 0.006852927152067423]
            sat_frac: 0.03763817623257637
            max_tilt_deg: 21.6251220703125
          tuned:
            chatter: [0.07422974705696106, 0.11123844236135483, 0.008778728544712067]
            sat_frac: 0.03762177377939224
            max_tilt_deg: 21.580886840820312
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 6.901695615852077, p50: 6.692174822092056, p95: 10.55230740457773, p99: 12.531150551512837}
          tilt_deg: {p95: 13.863097763061521, max: 21.62447738647461}
          chatter: [0.07507592290494358, 0.12083326333231525, 0.00695493371313205]
          sat_frac: {mean: 0.03761474263865239, max: 0.7052589654922485}
          margin_min: [0.4549151659011841, 0.7731857299804688, 0.1796649694442749]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 4.4199061933341, p50: 4.2768309358507395, p95: 7.214952632784843, p99: 8.67074999026954}
          tilt_deg: {p95: 14.092532444000243, max: 21.58124351501465}
          chatter: [0.07409949044813402, 0.1134380956136738, 0.008858347316163417]
          sat_frac: {mean: 0.0376299738559851, max: 0.7134572863578796}
          margin_min: [0.7101476192474365, 1.399606704711914, 0.8525514602661133]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.07507592439651489, 0.12083326280117035, 0.006954933516681194]
            sat_frac: 0.037614744156599045
            max_tilt_deg: 21.62447738647461
          tuned:
            chatter: [0.07409948855638504, 0.11343809962272644, 0.008858347311615944]
            sat_frac: 0.03762997314333916
            max_tilt_deg: 21.58124351501465
    scenario2:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 292.4734739935957, p50: 292.40134358406067, p95: 293.9447283744812, p99: 294.0367677807808}
          tilt_deg: {p95: 5.93965744972229, max: 6.021259307861328}
          chatter: [0.016660137403960107, 0.017512942429675604, 0.0014354549568906805]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9488710761070251, 18.11174774169922, 1.9476560354232788]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 262.09650305099785, p50: 262.06131279468536, p95: 262.8637954592705, p99: 262.90825843811035}
          tilt_deg: {p95: 7.347772789001465, max: 7.414889335632324}
          chatter: [0.01609615188135649, 0.01482982661218557, 0.002685702901089826]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.1126606464385986, 19.200443267822266, 2.3712363243103027]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.016660137102007866, 0.017512941733002663, 0.001435454934835434]
            sat_frac: 0.0
            max_tilt_deg: 6.021259307861328
          tuned:
            chatter: [0.016096152365207672, 0.014829827472567558, 0.002685702871531248]
            sat_frac: 0.0
            max_tilt_deg: 7.414889335632324
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 292.4761597532779, p50: 292.40328073501587, p95: 293.962687253952, p99: 294.05266284942627}
          tilt_deg: {p95: 5.927851033210755, max: 6.009801864624023}
          chatter: [0.016470189246319933, 0.017326806431810837, 0.0014330040232835017]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9493162035942078, 18.112524032592773, 1.9484037160873413]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 262.1016060002148, p50: 262.0660215616226, p95: 262.8725677728653, p99: 262.9187807440758}
          tilt_deg: {p95: 7.332756757736206, max: 7.400887489318848}
          chatter: [0.015930786361423088, 0.014685195790661965, 0.0026842124948416313]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.1128431558609009, 19.076522827148438, 2.3701980113983154]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.01647019013762474, 0.017326805740594864, 0.0014330040430650115]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.015930786728858948, 0.014685195870697498, 0.0026842125225812197]
            sat_frac: 0.0
            max_tilt_deg: 7.400887489318848
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 160
          divergence_ci95: [0.27387274156086244, 0.3539198743352186]
          rms_late_mm: {mean: 10.199845649450172, p50: 10.122232139110565, p95: 14.571195282042025, p99: 16.156343501061205}
          tilt_deg: {p95: 16.03651523590088, max: 22.894651412963867}
          chatter: [12.881924778223038, 12.764000467278741, 1.3204163822599433]
          sat_frac: {mean: 0.023072658220950292, max: 0.30193960666656494}
          margin_min: [-1.0379199981689453, -51.255615234375, -3.721607208251953]
          bounds_hold: 0.06818181818181818
        tuned:
          flights: 512
          diverged: 145
          divergence_ci95: [0.24590313536046604, 0.32373207676937765]
          rms_late_mm: {mean: 9.432852419209983, p50: 9.360780008137226, p95: 14.05518539249897, p99: 16.135190054774274}
          tilt_deg: {p95: 16.630201530456542, max: 24.72626304626465}
          chatter: [12.501660452226853, 12.94892109057559, 1.8583987369849182]
          sat_frac: {mean: 0.03284792621931339, max: 0.3959208130836487}
          margin_min: [-2.445180892944336, -33.157928466796875, -4.797021865844727]
          bounds_hold: 0.10354223433242507
        paired:
          flights: 344
          paper:
            chatter: [12.806567192077637, 12.688397407531738, 1.3148930072784424]
            sat_frac: 0.02282799407839775
            max_tilt_deg: 22.894651412963867
          tuned:
            chatter: [12.293980598449707, 12.768799781799316, 1.8373185396194458]
            sat_frac: 0.025172870606184006
            max_tilt_deg: 24.72626304626465
      tanh:
        paper:
          flights: 512
          diverged: 192
          divergence_ci95: [0.3341426983074157, 0.417719045623305]
          rms_late_mm: {mean: 10.18300836585695, p50: 10.11223765090108, p95: 14.724980201572182, p99: 16.54343167319894}
          tilt_deg: {p95: 16.27910680770874, max: 23.000022888183594}
          chatter: [11.941728526353836, 11.905456858873368, 1.298692142777145]
          sat_frac: {mean: 0.019920390849483736, max: 0.3095380961894989}
          margin_min: [-1.0256643295288086, -20.890052795410156, -3.565584659576416]
          bounds_hold: 0.096875
        tuned:
          flights: 512
          diverged: 172
          divergence_ci95: [0.29638194609723306, 0.37793659281183783]
          rms_late_mm: {mean: 9.423927614903626, p50: 9.332280606031418, p95: 14.02682475745678, p99: 15.928017962723972}
          tilt_deg: {p95: 16.624297523498534, max: 23.971471786499023}
          chatter: [11.93723370888654, 12.317114117566277, 1.8518433833823484]
          sat_frac: {mean: 0.03001752591739847, max: 0.4319136142730713}
          margin_min: [-2.4320826530456543, -32.9942626953125, -4.502375602722168]
          bounds_hold: 0.14411764705882352
        paired:
          flights: 311
          paper:
            chatter: [11.934881210327148, 11.897361755371094, 1.2989054918289185]
            sat_frac: 0.019427625462412834
            max_tilt_deg: 23.000022888183594
          tuned:
            chatter: [11.6419095993042, 12.052170753479004, 1.8159714937210083]
            sat_frac: 0.02151273936033249
            max_tilt_deg: 23.971471786499023
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 21.58 deg, limit 25 (the larger of 25 and the paper''s
        21.63)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.99x, 0.94x, 1.28x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.41 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.97x, 0.85x, 1.87x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 145 vs paper 160 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 24.73 deg, limit 25 (the larger of 25 and the paper''s
        22.89)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.96x, 1.01x, 1.40x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0252 vs paper 0.0228 + 0.02}
  gate_passed: true
