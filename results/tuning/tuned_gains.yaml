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
  date: '2026-12-25T14:54:45+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning/blend.yaml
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
  validate_horizon: 25.0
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
    scenario1: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,20.5',
      W6: 'uniform:10,30'}
    scenario2: {m: 'uniform:10%', I: 'uniform:10%', lag_pole: 'uniform:10,40'}
    scenario3: {m: 'uniform:10%', I: 'uniform:10%', Cd: 'uniform:20%', lam: 'uniform:0.5,0.8', t_fail: 'uniform:10,20.5',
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
  wall_s: 26.4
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
          rms_late_mm: {mean: 2.6604281042637012, p50: 2.5529966223984957, p95: 4.149972833693027, p99: 4.9571705888956785}
          tilt_deg: {p95: 10.48337984085083, max: 17.067434310913086}
          heading_deg: {p50: 0.2833424061536789, p95: 0.5109180241823197}
          chatter: [0.09009850540314801, 0.1393496949604014, 0.012787922284587694]
          sat_frac: {mean: 0.024995470565045252, max: 0.5257896780967712}
          margin_min: [0.948030412197113, 3.149322509765625, 0.268740177154541]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630451261997223, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.64344596862793
          tuned:
            chatter: [0.09009850025177002, 0.13934969902038574, 0.012787922285497189]
            sat_frac: 0.0249954704195261
            max_tilt_deg: 17.067434310913086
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
          rms_late_mm: {mean: 2.669629425099629, p50: 2.5557035114616156, p95: 4.184114001691341, p99: 4.990909229964017}
          tilt_deg: {p95: 10.481212186813353, max: 17.065521240234375}
          heading_deg: {p50: 0.28501036763191223, p95: 0.5206353843212127}
          chatter: [0.090021164760401, 0.1402767499384936, 0.012822635323573195]
          sat_frac: {mean: 0.02500015626901586, max: 0.5249900221824646}
          margin_min: [0.9480737447738647, 3.2187347412109375, 0.2788419723510742]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642913818359375
          tuned:
            chatter: [0.09002116322517395, 0.1402767449617386, 0.012822635471820831]
            sat_frac: 0.025000158697366714
            max_tilt_deg: 17.065521240234375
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
          rms_late_mm: {mean: 389.21637553721666, p50: 389.183908700943, p95: 389.66163992881775, p99: 389.69573736190796}
          tilt_deg: {p95: 5.846626329421997, max: 5.9804301261901855}
          heading_deg: {p50: 6.580814838409424, p95: 6.581979870796204}
          chatter: [0.02547696062902105, 0.026898094278294593, 0.004145201180563163]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.290293574333191, 22.04020881652832, 1.7969650030136108]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.025476960465312004, 0.026898093521595, 0.0041452012956142426]
            sat_frac: 0.0
            max_tilt_deg: 5.9804301261901855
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
          rms_late_mm: {mean: 389.21832252526656, p50: 389.1858011484146, p95: 389.66523706912994, p99: 389.6991980075836}
          tilt_deg: {p95: 5.841616368293762, max: 5.973208427429199}
          heading_deg: {p50: 6.580813646316528, p95: 6.581981134414673}
          chatter: [0.02535429850104265, 0.02675701409316389, 0.004143621972616529]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2902770042419434, 22.050230026245117, 1.7965322732925415]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.025354299694299698, 0.0267570149153471, 0.004143621772527695]
            sat_frac: 0.0
            max_tilt_deg: 5.973208427429199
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
          diverged: 33
          divergence_ci95: [0.046259166467464766, 0.08913409754114011]
          rms_late_mm: {mean: 11.691647066028947, p50: 8.804723620414734, p95: 13.882958050817251, p99: 33.31582315266117}
          tilt_deg: {p95: 13.37619485855102, max: 73.1854248046875}
          heading_deg: {p50: 0.4050452709197998, p95: 56.79612693786617}
          chatter: [29.05880386495889, 29.952747554022483, 1.864732690046625]
          sat_frac: {mean: 0.04998501639867625, max: 0.5381847023963928}
          margin_min: [-297.90167236328125, -809884.875, -41.47198486328125]
          bounds_hold: 0.022964509394572025
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734399795532227, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [20.14513397216797, 21.325103759765625, 1.526356816291809]
            sat_frac: 0.0234668031334877
            max_tilt_deg: 18.548004150390625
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
          diverged: 49
          divergence_ci95: [0.0731491689139741, 0.12427865911195063]
          rms_late_mm: {mean: 9.435805206973564, p50: 8.786242455244064, p95: 13.698475807905197, p99: 28.86410042643543}
          tilt_deg: {p95: 13.35001697540283, max: 38.8375358581543}
          heading_deg: {p50: 0.381173312664032, p95: 62.27893867492667}
          chatter: [19.797422785995845, 20.75429553244078, 1.8430550793592153]
          sat_frac: {mean: 0.04708181502856716, max: 0.5465813875198364}
          margin_min: [-3.2793545722961426, -64.35395050048828, -5.849428176879883]
          bounds_hold: 0.028077753779697623
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.89932632446289, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [19.475704193115234, 20.48180389404297, 1.4642881155014038]
            sat_frac: 0.019676586613059044
            max_tilt_deg: 18.29734230041504
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 17.07 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.40x, 1.02x, 1.26x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 5.98 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.76x, 0.77x, 1.44x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 33 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 1 (only tuned 0,
        only paper 1: sign test p = 1, fails at <= 0.05); largest 18.55 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.59x, 1.67x, 1.15x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0235 vs paper 0.0182 + 0.02}
  gate_passed: true
