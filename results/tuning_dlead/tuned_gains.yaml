k: [1.6998481750488281, 8.045063972473145, 17.41252326965332, 8.346126556396484, 2.4860470294952393, 3.185454845428467]
l: [1.3687723875045776, 23.277416229248047, 2.4885668754577637]
Ld: [3.6718387603759766, 5.692708969116211, 1.2232005596160889, 3.260653257369995, 6.253538131713867,
  7.8295512199401855]
a:
- [0.94091796875, 1.3202755451202393]
- [25.49359893798828, 13.647640228271484]
- [83.70442199707031, 25.714574813842773]
- [590.5782470703125, 67.90557861328125]
- [1.0706785917282104, 1.2581030130386353]
- [35.06794357299805, 9.195831298828125]
eps: 0.39444082975387573
lead: 1.1171084664629678
cross: 1.003851075345692
dlead: [0.3673945963382721, 0.3146657943725586, 0.0, 0.0, 0.19818128645420074, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
provenance:
  date: '2026-12-24T11:37:22+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_dlead/start.yaml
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
  tune_lead: false
  tune_cross: false
  tune_dlead: true
  law: sat
  mode: reverse
  monitor: 0
  resample: false
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 30
  best_step: 27
  loss_start: 3.0849854946136475
  loss_best: 0.6701806783676147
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
    chatter_margin: 0.1
    w_chatter: 10.0
    max_saturation: 0.02
    saturation_margin: 0.5
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 328.5
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.047008956713398, p50: 8.670510724186897, p95: 14.00404144078493, p99: 15.242387196049092}
          tilt_deg: {p95: 10.176102066040038, max: 16.643461227416992}
          chatter: [0.06446881750161992, 0.13630452765210066, 0.010110764371347614]
          sat_frac: {mean: 0.024914252828239114, max: 0.5197920799255371}
          margin_min: [0.6013331413269043, 1.1752796173095703, 0.18298053741455078]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.632845731317502, p50: 3.4901772160083055, p95: 6.171070341952145, p99: 7.993813310749824}
          tilt_deg: {p95: 10.368763065338134, max: 16.90725326538086}
          chatter: [0.06800681732056546, 0.1407458213652717, 0.013963610565042472]
          sat_frac: {mean: 0.025011089350300608, max: 0.5129948258399963}
          margin_min: [0.9953141808509827, 2.065816879272461, 0.8137612342834473]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.06800682097673416, 0.14074581861495972, 0.013963610865175724]
            sat_frac: 0.0250110886991024
            max_tilt_deg: 16.90725326538086
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.156713195807242, p50: 8.736766409128904, p95: 14.302076678723095, p99: 15.706768818199633}
          tilt_deg: {p95: 10.174849224090575, max: 16.642921447753906}
          chatter: [0.0643260387259943, 0.14098467148141935, 0.010251578638417413]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011761426925659, 1.3140945434570312, 0.20025789737701416]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.6515848153158004, p50: 3.492988529615104, p95: 6.204861192964017, p99: 8.086913954466576}
          tilt_deg: {p95: 10.369885110855103, max: 16.90757942199707}
          chatter: [0.06817409774157568, 0.14709649975702632, 0.014198646095792355]
          sat_frac: {mean: 0.024924405246565584, max: 0.5097960829734802}
          margin_min: [0.9946309924125671, 2.154451370239258, 0.8285616636276245]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.0681740939617157, 0.14709649980068207, 0.014198645949363708]
            sat_frac: 0.02492440491914749
            max_tilt_deg: 16.90757942199707
    scenario2:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.57860836433247, p50: 413.4766012430191, p95: 415.65907150506973, p99: 415.78924536705017}
          tilt_deg: {p95: 5.93965744972229, max: 6.021259784698486}
          chatter: [0.03332027119176928, 0.03502587787079392, 0.002870909927878529]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9488710761070251, 18.111759185791016, 1.9476559162139893]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 385.7458351412788, p50: 385.68538427352905, p95: 386.2642839550972, p99: 386.381673514843}
          tilt_deg: {p95: 5.379508328437805, max: 5.4562482833862305}
          chatter: [0.01978802206213004, 0.021644296843078337, 0.004803618367986928]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.3351787328720093, 21.73645782470703, 2.154885768890381]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.019788023084402084, 0.02164429798722267, 0.004803618416190147]
            sat_frac: 0.0
            max_tilt_deg: 5.4562482833862305
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.58240507543087, p50: 413.4793430566788, p95: 415.684449672699, p99: 415.8116805553436}
          tilt_deg: {p95: 5.927849984169006, max: 6.009801864624023}
          chatter: [0.03294038302919944, 0.034653603037440917, 0.0028660081552516203]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9493162035942078, 18.11251449584961, 1.9484037160873413]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 385.7492569950409, p50: 385.6887072324753, p95: 386.2688347697258, p99: 386.3871142268181}
          tilt_deg: {p95: 5.37545428276062, max: 5.454167366027832}
          chatter: [0.01969764604655211, 0.021543034035858, 0.004802408765499422]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.3352105617523193, 21.708559036254883, 2.15425968170166]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.01969764567911625, 0.02154303342103958, 0.004802408628165722]
            sat_frac: 0.0
            max_tilt_deg: 5.454167366027832
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.650834183292416, p50: 11.345196515321732, p95: 16.748163942247622, p99: 19.448155090212826}
          tilt_deg: {p95: 12.632899951934814, max: 31.901830673217773}
          chatter: [12.683481341316586, 12.734400512049438, 1.324746588235179]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.247964859008789, -119.43011474609375, -3.716513156890869]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 99
          divergence_ci95: [0.16148547959457243, 0.22980036098547674]
          rms_late_mm: {mean: 9.61050193657598, p50: 9.229791350662708, p95: 14.468521624803543, p99: 19.121550023555752}
          tilt_deg: {p95: 12.431536102294919, max: 16.947406768798828}
          chatter: [12.388451635115949, 13.080774218349134, 2.0551423333747625]
          sat_frac: {mean: 0.0285232152032145, max: 0.36425429582595825}
          margin_min: [-1.52090585231781, -21.37914276123047, -6.5928425788879395]
          bounds_hold: 0.053268765133171914
        paired:
          flights: 375
          paper:
            chatter: [12.70257568359375, 12.751258850097656, 1.326850414276123]
            sat_frac: 0.01751512847840786
            max_tilt_deg: 31.901830673217773
          tuned:
            chatter: [12.136124610900879, 12.858450889587402, 2.027451276779175]
            sat_frac: 0.01911448873579502
            max_tilt_deg: 16.947406768798828
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742268370797644, p50: 11.338693089783192, p95: 17.116516828536987, p99: 20.873971283435825}
          tilt_deg: {p95: 12.851597785949707, max: 29.093475341796875}
          chatter: [11.806026936975742, 11.899327135505564, 1.3088388376571565]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.883750915527344, -173.7077178955078, -3.549251079559326]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 129
          divergence_ci95: [0.21629080364256667, 0.2913098444699571]
          rms_late_mm: {mean: 9.813742417910236, p50: 9.319513104856014, p95: 14.908422250300644, p99: 20.109668225049994}
          tilt_deg: {p95: 12.595340919494626, max: 75.4554443359375}
          chatter: [23.570280030253038, 17.77541138920398, 2.0660952211360084]
          sat_frac: {mean: 0.027966880993358305, max: 0.38224709033966064}
          margin_min: [-521.5498046875, -2570014.0, -17.336227416992188]
          bounds_hold: 0.07571801566579635
        paired:
          flights: 337
          paper:
            chatter: [11.841429710388184, 11.933954238891602, 1.3129327297210693]
            sat_frac: 0.014445259235799313
            max_tilt_deg: 29.093475341796875
          tuned:
            chatter: [11.809650421142578, 12.428178787231445, 2.0087430477142334]
            sat_frac: 0.01641005277633667
            max_tilt_deg: 24.61734962463379
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.91 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.05x, 1.03x, 1.38x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 5.46 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.59x, 0.62x, 1.67x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 99 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 16.95 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.96x, 1.01x, 1.53x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0191 vs paper 0.0175 + 0.02}
  gate_passed: true
