k: [1.7438268661499023, 6.71071720123291, 17.429580688476562, 12.266485214233398, 2.156001567840576, 2.637993812561035]
l: [1.1225135326385498, 22.372589111328125, 2.6078507900238037]
Ld: [3.5951263904571533, 7.100942134857178, 2.2200143337249756, 3.515171766281128, 6.39186954498291, 8.969231605529785]
a:
- [1.203776478767395, 1.553454875946045]
- [21.887653350830078, 9.674933433532715]
- [78.96458435058594, 20.76516342163086]
- [505.983154296875, 56.60655212402344]
- [1.2491400241851807, 1.6821110248565674]
- [36.37663650512695, 8.437289237976074]
eps: 0.3146806061267853
lead: 0.9999196529388428
provenance:
  date: '2026-12-17T02:44:14+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning/tuned_gains.yaml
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
  tune_lead: true
  law: sat
  mode: reverse
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 0.6781010627746582
  loss_best: 0.6551091074943542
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
  wall_s: 736.1
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.04701032459343, p50: 8.670518640428782, p95: 14.004037482663987, p99: 15.242389980703592}
          tilt_deg: {p95: 10.176101064682006, max: 16.64346694946289}
          chatter: [0.06446881698502693, 0.13630449688935187, 0.01011076519262133]
          sat_frac: {mean: 0.024913471899708384, max: 0.5197920799255371}
          margin_min: [0.6013333797454834, 1.1752796173095703, 0.18298053741455078]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 4.342955532592896, p50: 4.22775000333786, p95: 6.67374834883958, p99: 8.70961645618081}
          tilt_deg: {p95: 10.176570081710816, max: 16.702470779418945}
          chatter: [0.061181524408311816, 0.12341386734624393, 0.013341082180886588]
          sat_frac: {mean: 0.024932995538620162, max: 0.5237904787063599}
          margin_min: [0.7536963224411011, 1.4685745239257812, 0.9661896228790283]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630449771881104, 0.0101107656955719]
            sat_frac: 0.024913473054766655
            max_tilt_deg: 16.64346694946289
          tuned:
            chatter: [0.06118152290582657, 0.12341386824846268, 0.013341082260012627]
            sat_frac: 0.024932995438575745
            max_tilt_deg: 16.702470779418945
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.156714495475171, p50: 8.736766874790192, p95: 14.30207695811987, p99: 15.706768408417702}
          tilt_deg: {p95: 10.174848985671996, max: 16.642929077148438}
          chatter: [0.06432604098517913, 0.14098467755684396, 0.010251578018142027]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011766195297241, 1.3140945434570312, 0.20025789737701416]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 4.365274739484448, p50: 4.239665111526847, p95: 6.7252767039462915, p99: 8.764151455834506}
          tilt_deg: {p95: 10.175029182434082, max: 16.702152252197266}
          chatter: [0.06096760695436387, 0.12828087269735988, 0.013533996131627646]
          sat_frac: {mean: 0.024957985644505243, max: 0.5213914513587952}
          margin_min: [0.7534352540969849, 1.5632820129394531, 0.9852485656738281]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604789733887, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642929077148438
          tuned:
            chatter: [0.06096760556101799, 0.1282808780670166, 0.013533995486795902]
            sat_frac: 0.024957986548542976
            max_tilt_deg: 16.702152252197266
    scenario2:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.5786076076329, p50: 413.4766012430191, p95: 415.65907150506973, p99: 415.78924536705017}
          tilt_deg: {p95: 5.93965744972229, max: 6.021259307861328}
          chatter: [0.03332027311262209, 0.03502587880575447, 0.002870909913781361]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9488710761070251, 18.11174774169922, 1.9476560354232788]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 369.35496906517074, p50: 369.33067440986633, p95: 370.1786294579506, p99: 370.23064225912094}
          tilt_deg: {p95: 7.463768792152405, max: 7.533095836639404}
          chatter: [0.02805408014319255, 0.0252547960371885, 0.005303158626702498]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0753611326217651, 20.131423950195312, 2.46382474899292]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027420401573, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259307861328
          tuned:
            chatter: [0.02805408090353012, 0.02525479532778263, 0.005303158890455961]
            sat_frac: 0.0
            max_tilt_deg: 7.533095836639404
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.5824058903381, p50: 413.4793430566788, p95: 415.684449672699, p99: 415.8116805553436}
          tilt_deg: {p95: 5.927851033210755, max: 6.009801864624023}
          chatter: [0.032940379318461055, 0.034653605391213205, 0.0028660081361522316]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9493162035942078, 18.112524032592773, 1.9484037160873413]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 369.3665657774545, p50: 369.3411946296692, p95: 370.1948791742325, p99: 370.247238278389}
          tilt_deg: {p95: 7.443549847602844, max: 7.513742446899414}
          chatter: [0.027625462938885903, 0.024758262265095254, 0.005296215658745496]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0749670267105103, 20.017345428466797, 2.463329315185547]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.0028660083189606667]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.027625463902950287, 0.024758262559771538, 0.005296215880662203]
            sat_frac: 0.0
            max_tilt_deg: 7.513742446899414
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.65083354639589, p50: 11.345190461724997, p95: 16.74809670075774, p99: 19.44815579801798}
          tilt_deg: {p95: 12.632903289794921, max: 31.90400505065918}
          chatter: [12.683481165971706, 12.734400537278917, 1.3247465847661255]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.2481255531311035, -119.44505310058594, -3.7165136337280273]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 105
          divergence_ci95: [0.17236254474087015, 0.24218625734567395]
          rms_late_mm: {mean: 9.51512481591662, p50: 9.060336276888847, p95: 14.734461903572083, p99: 18.577608913183212}
          tilt_deg: {p95: 12.850512123107908, max: 17.545190811157227}
          chatter: [12.57822086887219, 13.184287166126824, 2.090104160056946]
          sat_frac: {mean: 0.028590038006882704, max: 0.35665732622146606}
          margin_min: [-2.477867603302002, -22.714038848876953, -5.480629920959473]
          bounds_hold: 0.06388206388206388
        paired:
          flights: 374
          paper:
            chatter: [12.681099891662598, 12.72925090789795, 1.3244508504867554]
            sat_frac: 0.017294688150286674
            max_tilt_deg: 31.90400505065918
          tuned:
            chatter: [12.404894828796387, 13.05159854888916, 2.074747085571289]
            sat_frac: 0.020670875906944275
            max_tilt_deg: 17.545190811157227
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742276129998332, p50: 11.338707059621811, p95: 17.116645351052284, p99: 20.87397463619709}
          tilt_deg: {p95: 12.85159969329834, max: 29.07952308654785}
          chatter: [11.80602699430807, 11.899327854257175, 1.308838851640651]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.881669044494629, -173.77432250976562, -3.5492491722106934]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 135
          divergence_ci95: [0.22736711813482202, 0.3034964914841968]
          rms_late_mm: {mean: 9.568689181037069, p50: 9.110033512115479, p95: 14.86625261604786, p99: 17.803949415683746}
          tilt_deg: {p95: 12.663794898986815, max: 23.977420806884766}
          chatter: [12.017134136483271, 12.523272939322798, 2.098466370086771]
          sat_frac: {mean: 0.027168973027889072, max: 0.37185126543045044}
          margin_min: [-2.4615750312805176, -19.92828369140625, -5.246868133544922]
          bounds_hold: 0.09283819628647215
        paired:
          flights: 337
          paper:
            chatter: [11.841428756713867, 11.933955192565918, 1.3129327297210693]
            sat_frac: 0.014445259235799313
            max_tilt_deg: 29.07952308654785
          tuned:
            chatter: [11.757721900939941, 12.282139778137207, 2.0578458309173584]
            sat_frac: 0.016997354105114937
            max_tilt_deg: 23.977420806884766
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.70 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.95x, 0.91x, 1.32x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.53 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.84x, 0.72x, 1.85x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 105 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 17.55 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.98x, 1.03x, 1.57x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0207 vs paper 0.0173 + 0.02}
  gate_passed: true
