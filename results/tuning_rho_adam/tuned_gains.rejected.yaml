k: [1.6914952993392944, 6.354926109313965, 18.880748748779297, 8.17250919342041, 2.7106237411499023, 3.292978525161743]
l: [1.082457423210144, 20.48078155517578, 2.6064252853393555]
Ld: [3.177450180053711, 5.347340106964111, 1.5219192504882812, 3.1240432262420654, 5.224634170532227,
  5.744293212890625]
a:
- [0.9749481081962585, 1.289198398590088]
- [29.000225067138672, 14.688528060913086]
- [88.80145263671875, 27.90993881225586]
- [549.7132568359375, 77.79449462890625]
- [1.016754388809204, 1.3221337795257568]
- [38.133338928222656, 8.62070369720459]
eps: 0.39615505933761597
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T11:50:21+00:00'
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
  lr: 0.02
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
  tune_dlead: false
  law: sat
  mode: reverse
  monitor: 32
  resample: false
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 20
  best_step: 19
  loss_start: 2.9112813472747803
  loss_best: 1.092036485671997
  monitor_flights: [1610612736, 1610612768]
  monitor_loss_start: 2.840296506881714
  monitor_loss_best: 2.2489278316497803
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
  wall_s: 293.8
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.047008466041007, p50: 8.670509792864323, p95: 14.004044793546198, p99: 15.24239039979875}
          tilt_deg: {p95: 10.1761013507843, max: 16.64344596862793}
          heading_deg: {p50: 0.40514740347862244, p95: 0.7247424006462097}
          chatter: [0.06446881840747665, 0.1363045150792459, 0.010110765292665747]
          sat_frac: {mean: 0.024914252828239114, max: 0.5197920799255371}
          margin_min: [0.6013336181640625, 1.1752777099609375, 0.18298077583312988]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.977425851189764, p50: 3.8654031231999397, p95: 6.592912110500036, p99: 8.214548621326681}
          tilt_deg: {p95: 10.23561005592346, max: 16.621536254882812}
          heading_deg: {p50: 0.16402621567249298, p95: 0.2969575524330139}
          chatter: [0.04759811198891839, 0.11175802264915546, 0.014009697008077637]
          sat_frac: {mean: 0.02532346448970202, max: 0.5245901346206665}
          margin_min: [0.6799226999282837, -0.4593982696533203, 0.8526853322982788]
          bounds_hold: 0.998046875
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630451261997223, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.64344596862793
          tuned:
            chatter: [0.04759811609983444, 0.1117580235004425, 0.014009697362780571]
            sat_frac: 0.02532346546649933
            max_tilt_deg: 16.621536254882812
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.156713327229227, p50: 8.736765012145042, p95: 14.302080683410168, p99: 15.7067752443254}
          tilt_deg: {p95: 10.174845695495604, max: 16.642913818359375}
          heading_deg: {p50: 0.4089660197496414, p95: 0.7467407375574112}
          chatter: [0.06432603763823863, 0.14098465577262687, 0.010251578315546794]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011761426925659, 1.3140945434570312, 0.20025789737701416]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.9983922251849435, p50: 3.8777742302045226, p95: 6.65631203446537, p99: 8.251211065798993}
          tilt_deg: {p95: 10.23469181060791, max: 16.621444702148438}
          heading_deg: {p50: 0.16460509598255157, p95: 0.300457301735878}
          chatter: [0.04755671971724951, 0.11543758321931819, 0.014101992503128713]
          sat_frac: {mean: 0.025343768767925212, max: 0.5245901346206665}
          margin_min: [0.6807854175567627, -0.34949684143066406, 0.8683959245681763]
          bounds_hold: 0.998046875
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642913818359375
          tuned:
            chatter: [0.04755672067403793, 0.1154375821352005, 0.014101993292570114]
            sat_frac: 0.025343768298625946
            max_tilt_deg: 16.621444702148438
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario2:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.57860836433247, p50: 413.4766012430191, p95: 415.65907150506973, p99: 415.78924536705017}
          tilt_deg: {p95: 5.93965744972229, max: 6.021259784698486}
          heading_deg: {p50: 7.1535961627960205, p95: 7.155098509788513}
          chatter: [0.03332027119176928, 0.03502587787079392, 0.002870909927878529]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9488710761070251, 18.111759185791016, 1.9476559162139893]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 383.6349285556935, p50: 383.6038112640381, p95: 384.13881063461304, p99: 384.1749972105026}
          tilt_deg: {p95: 5.877102994918824, max: 6.109212398529053}
          heading_deg: {p50: 6.288559198379517, p95: 6.289250707626342}
          chatter: [0.01591443020697625, 0.016813478388939984, 0.005222137579039554]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0621261596679688, 18.657127380371094, 2.350126266479492]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.0159144289791584, 0.016813479363918304, 0.005222138017416]
            sat_frac: 0.0
            max_tilt_deg: 6.109212398529053
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 413.58240507543087, p50: 413.4793430566788, p95: 415.684449672699, p99: 415.8116805553436}
          tilt_deg: {p95: 5.927849984169006, max: 6.009801864624023}
          heading_deg: {p50: 7.15359902381897, p95: 7.155099320411682}
          chatter: [0.03294038302919944, 0.034653603037440917, 0.0028660081552516203]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9493162035942078, 18.11251449584961, 1.9484037160873413]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 383.6406342452392, p50: 383.6095333099365, p95: 384.14645344018936, p99: 384.1833260655403}
          tilt_deg: {p95: 5.870704245567322, max: 6.10612678527832}
          heading_deg: {p50: 6.288561582565308, p95: 6.28925256729126}
          chatter: [0.01578407643319224, 0.01668853624141775, 0.0052270322676122305]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.0621446371078491, 18.6353702545166, 2.3506228923797607]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.01578407548367977, 0.01668853685259819, 0.005227032117545605]
            sat_frac: 0.0
            max_tilt_deg: 6.10612678527832
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.650832511593032, p50: 11.3451830111444, p95: 16.748073976486918, p99: 19.448270816355944}
          tilt_deg: {p95: 12.632909393310547, max: 31.90269660949707}
          heading_deg: {p50: 0.3737364709377289, p95: 0.7354971468448639}
          chatter: [12.683481284550258, 12.73440035058077, 1.324746581139388]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.2480316162109375, -119.4359130859375, -3.7165141105651855]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 23
          divergence_ci95: [0.030117718759024466, 0.06650394273875553]
          rms_late_mm: {mean: 12.461258626994361, p50: 9.700259193778038, p95: 14.901914075016972, p99: 113.48516821861273}
          tilt_deg: {p95: 12.100401115417476, max: 70.32203674316406}
          heading_deg: {p50: 0.20325806736946106, p95: 61.87894668579101}
          chatter: [13.043919625701593, 13.659934140421862, 2.115852495522099]
          sat_frac: {mean: 0.038202305804321005, max: 0.5377848744392395}
          margin_min: [-55.19976806640625, -3837.009521484375, -12.612119674682617]
          bounds_hold: 0.065439672801636
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734399795532227, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [12.716450691223145, 13.353060722351074, 1.7577760219573975]
            sat_frac: 0.010613744147121906
            max_tilt_deg: 16.961999893188477
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742274992473838, p50: 11.338701471686363, p95: 17.116649076342583, p99: 20.87390199303627}
          tilt_deg: {p95: 12.85159969329834, max: 29.08015251159668}
          heading_deg: {p50: 0.36967235803604126, p95: 0.741265594959259}
          chatter: [11.806027155118255, 11.89932749488137, 1.3088388332873147]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.881770610809326, -173.77137756347656, -3.5492496490478516]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 33
          divergence_ci95: [0.046259166467464766, 0.08913409754114011]
          rms_late_mm: {mean: 15.742177547136464, p50: 9.715008549392223, p95: 15.33618429675698, p99: 117.01479524373953}
          tilt_deg: {p95: 12.130184078216551, max: 69.58279418945312}
          heading_deg: {p50: 0.2066330462694168, p95: 66.08527603149406}
          chatter: [13.185508647393085, 13.829901993896867, 2.1138939204196094]
          sat_frac: {mean: 0.038255261492551866, max: 0.5417832732200623}
          margin_min: [-97.52799987792969, -63221.640625, -18.61764907836914]
          bounds_hold: 0.08768267223382047
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.89932632446289, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [12.531455993652344, 13.11181926727295, 1.7071837186813354]
            sat_frac: 0.01026451587677002
            max_tilt_deg: 16.961090087890625
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 16.62 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.74x, 0.82x, 1.39x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: false, detail: hold on 99.80 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 6.11 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.48x, 0.48x, 1.82x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 23 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 1 (only tuned 0,
        only paper 1: sign test p = 1, fails at <= 0.05); largest 16.96 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.00x, 1.05x, 1.33x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0106 vs paper 0.0182 + 0.02}
  gate_passed: false
