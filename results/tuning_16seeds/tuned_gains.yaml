k: [1.4518311023712158, 6.5066914558410645, 17.248634338378906, 15.443259239196777, 1.507271409034729,
  2.666649103164673]
l: [1.0817058086395264, 23.702024459838867, 2.662883758544922]
Ld: [4.560136795043945, 5.6106085777282715, 3.0175726413726807, 4.478027820587158, 5.483410835266113,
  5.982968330383301]
a:
- [1.0777133703231812, 1.506823182106018]
- [24.451007843017578, 9.913087844848633]
- [63.05279541015625, 16.793012619018555]
- [422.1539611816406, 46.0573844909668]
- [1.242553949356079, 1.7055379152297974]
- [30.155031204223633, 7.703755855560303]
eps: 0.2920468747615814
lead: 1.0
cross: 1.0
provenance:
  date: '2026-12-22T13:36:26+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: paper
  airframe: null
  seeds: 16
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
  law: sat
  mode: reverse
  monitor: 0
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741840]
  validation_flights: [0, 512]
  steps: 60
  best_step: 57
  loss_start: 2.7416141033172607
  loss_best: 1.2114007472991943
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
  wall_s: 649.8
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
          rms_late_mm: {mean: 5.01243587495992, p50: 4.864763468503952, p95: 7.694580079987643, p99: 9.696100624278186}
          tilt_deg: {p95: 10.27133936882019, max: 16.784523010253906}
          chatter: [0.06738503157248488, 0.12830483656580327, 0.012488126048992854]
          sat_frac: {mean: 0.02487520642353047, max: 0.5213914513587952}
          margin_min: [0.7080752849578857, 4.300508499145508, 0.8946170806884766]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.06738503277301788, 0.1283048391342163, 0.012488126754760742]
            sat_frac: 0.024875206872820854
            max_tilt_deg: 16.784523010253906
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
          rms_late_mm: {mean: 5.040318022793144, p50: 4.889355273917317, p95: 7.73020063061267, p99: 9.724845448508859}
          tilt_deg: {p95: 10.271210193634031, max: 16.78416633605957}
          chatter: [0.06681628262595041, 0.13121934550144942, 0.01260522484426474]
          sat_frac: {mean: 0.024926748033976764, max: 0.5205917358398438}
          margin_min: [0.7074862718582153, 4.42619514465332, 0.913507342338562]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.0668162852525711, 0.13121935725212097, 0.012605225667357445]
            sat_frac: 0.024926748126745224
            max_tilt_deg: 16.78416633605957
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
          rms_late_mm: {mean: 377.33450037194416, p50: 377.2953748703003, p95: 378.3502832055092, p99: 378.41165482997894}
          tilt_deg: {p95: 7.1871502161026, max: 7.263102054595947}
          chatter: [0.04076357101803296, 0.03829598827724112, 0.004944537573464913]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0254501104354858, 21.665260314941406, 2.540436029434204]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.04076357185840607, 0.038295987993478775, 0.00494453776627779]
            sat_frac: 0.0
            max_tilt_deg: 7.263102054595947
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
          rms_late_mm: {mean: 377.3432696470991, p50: 377.3036450147629, p95: 378.3665120601654, p99: 378.4292757511139}
          tilt_deg: {p95: 7.162434053421021, max: 7.238698482513428}
          chatter: [0.039801505976356566, 0.03750904538173927, 0.004927626871904067]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0259748697280884, 21.753414154052734, 2.538424491882324]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.03980150446295738, 0.037509046494960785, 0.004927626810967922]
            sat_frac: 0.0
            max_tilt_deg: 7.238698482513428
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.650832521448296, p50: 11.3451830111444, p95: 16.748073976486918, p99: 19.448270816355944}
          tilt_deg: {p95: 12.632909393310547, max: 31.90269660949707}
          chatter: [12.683481299687946, 12.73440035058077, 1.3247465808240195]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.2480316162109375, -119.4359130859375, -3.7165141105651855]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 97
          divergence_ci95: [0.15787017585478835, 0.22566134422309586]
          rms_late_mm: {mean: 9.941857332834996, p50: 9.55990795046091, p95: 14.779961574822662, p99: 16.97030734270811}
          tilt_deg: {p95: 12.466262340545654, max: 23.84922981262207}
          chatter: [14.063354682922363, 14.89971138597971, 1.866259961386761]
          sat_frac: {mean: 0.0306894108540861, max: 0.35065972805023193}
          margin_min: [-2.5393295288085938, -189.99142456054688, -4.918060779571533]
          bounds_hold: 0.0819277108433735
        paired:
          flights: 377
          paper:
            chatter: [12.683411598205566, 12.736676216125488, 1.3245484828948975]
            sat_frac: 0.017760535702109337
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [13.869093894958496, 14.76383113861084, 1.85465669631958]
            sat_frac: 0.02167833223938942
            max_tilt_deg: 16.8236141204834
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742274978818083, p50: 11.338701471686363, p95: 17.116649076342583, p99: 20.87390199303627}
          tilt_deg: {p95: 12.85159969329834, max: 29.08015251159668}
          chatter: [11.80602716630505, 11.899327485092924, 1.308838833112521]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.881770610809326, -173.77137756347656, -3.5492496490478516]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 118
          divergence_ci95: [0.19607853064656885, 0.2688733547040476]
          rms_late_mm: {mean: 9.876370086065176, p50: 9.566476568579674, p95: 14.647391065955157, p99: 17.600786592811346}
          tilt_deg: {p95: 12.466234159469602, max: 65.60260009765625}
          chatter: [13.053829797028285, 13.729960961995392, 1.8597220342776497]
          sat_frac: {mean: 0.026179375739172478, max: 0.36385446786880493}
          margin_min: [-18.148910522460938, -1243.0736083984375, -6.129856109619141]
          bounds_hold: 0.1218274111675127
        paired:
          flights: 340
          paper:
            chatter: [11.804634094238281, 11.900345802307129, 1.308584451675415]
            sat_frac: 0.015396193601191044
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [12.835906028747559, 13.538500785827637, 1.8326679468154907]
            sat_frac: 0.017434202134609222
            max_tilt_deg: 16.815805435180664
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.78 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.05x, 0.94x, 1.24x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.26 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 1.22x, 1.09x, 1.72x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 97 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 16.82 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.09x, 1.16x, 1.40x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0217 vs paper 0.0178 + 0.02}
  gate_passed: true
