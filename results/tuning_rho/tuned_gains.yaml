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
  date: '2026-12-25T09:52:56+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_rho/start.yaml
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
  wall_s: 73.9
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
          rms_late_mm: {mean: 2.4736770679965048, p50: 2.3727836087346077, p95: 3.852620313409716, p99: 4.662432661280035}
          tilt_deg: {p95: 10.499730157852172, max: 17.212017059326172}
          heading_deg: {p50: 0.29811130464076996, p95: 0.5363690227270126}
          chatter: [0.09938476466049906, 0.1487759982701391, 0.012605062755028484]
          sat_frac: {mean: 0.024957985511719016, max: 0.5277888774871826}
          margin_min: [0.9848228693008423, 3.8301124572753906, 0.21600186824798584]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630451261997223, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.64344596862793
          tuned:
            chatter: [0.09938476234674454, 0.14877599477767944, 0.012605063617229462]
            sat_frac: 0.024957984685897827
            max_tilt_deg: 17.212017059326172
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
          rms_late_mm: {mean: 2.481901257397112, p50: 2.3742467164993286, p95: 3.8769418839365244, p99: 4.677837947383523}
          tilt_deg: {p95: 10.498034858703612, max: 17.210397720336914}
          heading_deg: {p50: 0.30004124343395233, p95: 0.547682386636734}
          chatter: [0.09930469318351243, 0.14959786146937404, 0.012639936750019842]
          sat_frac: {mean: 0.024968918825834407, max: 0.5273890495300293}
          margin_min: [0.9848313331604004, 3.8893661499023438, 0.22520780563354492]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642913818359375
          tuned:
            chatter: [0.0993046909570694, 0.14959785342216492, 0.012639936059713364]
            sat_frac: 0.024968918412923813
            max_tilt_deg: 17.210397720336914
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
          rms_late_mm: {mean: 392.94074423378333, p50: 392.9078131914139, p95: 393.3799281716347, p99: 393.4133258461952}
          tilt_deg: {p95: 5.563306593894959, max: 5.698991775512695}
          heading_deg: {p50: 6.6628007888793945, p95: 6.663960313796997}
          chatter: [0.02782312336785253, 0.029867828998249024, 0.003917836434538913]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.3154877424240112, 22.47275733947754, 1.7470722198486328]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.02782312221825123, 0.029867829754948616, 0.003917836584150791]
            sat_frac: 0.0
            max_tilt_deg: 5.698991775512695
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
          rms_late_mm: {mean: 392.94232439715415, p50: 392.90930330753326, p95: 393.3827579021454, p99: 393.4163126349449}
          tilt_deg: {p95: 5.558646154403687, max: 5.69319486618042}
          heading_deg: {p50: 6.6628029346466064, p95: 6.663962244987488}
          chatter: [0.02769784864358371, 0.029732267459621653, 0.003916582827514503]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.3155003786087036, 22.485382080078125, 1.7468364238739014]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.02769784815609455, 0.029732268303632736, 0.003916583023965359]
            sat_frac: 0.0
            max_tilt_deg: 5.69319486618042
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
    scenario3:
      sat:
        paper:
          flights: 512
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 11.650833069647431, p50: 11.345192324370146, p95: 16.748116910457604, p99: 19.448268972337246}
          tilt_deg: {p95: 12.632902765274046, max: 31.900859832763672}
          heading_deg: {p50: 0.37373676896095276, p95: 0.7354965716600418}
          chatter: [12.683481423312394, 12.734400277415281, 1.324746581139388]
          sat_frac: {mean: 0.018183202768562647, max: 0.2746901214122772}
          margin_min: [-3.2478904724121094, -119.42353820800781, -3.7165141105651855]
          bounds_hold: 0.07407407407407407
        tuned:
          flights: 512
          diverged: 44
          divergence_ci95: [0.06463895595699302, 0.11340307081351926]
          rms_late_mm: {mean: 11.379841314111319, p50: 8.678666315972805, p95: 13.911235146224497, p99: 39.44736707955587}
          tilt_deg: {p95: 14.181994342803955, max: 77.12181091308594}
          heading_deg: {p50: 0.4670383632183075, p95: 61.79033260345452}
          chatter: [31.769331571383354, 30.647955792581932, 1.8828495554944389]
          sat_frac: {mean: 0.0582023597895526, max: 0.5437824726104736}
          margin_min: [-272.23297119140625, -740408.1875, -44.26115417480469]
          bounds_hold: 0.019230769230769232
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734400749206543, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.900859832763672
          tuned:
            chatter: [22.45886993408203, 23.827590942382812, 1.5547540187835693]
            sat_frac: 0.03120867908000946
            max_tilt_deg: 77.12181091308594
          tilted: {limit_deg: 25.0, paper: 1, tuned: 1, only_paper: 1, only_tuned: 1}
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742268268379473, p50: 11.338693089783192, p95: 17.116516828536987, p99: 20.873971283435825}
          tilt_deg: {p95: 12.851597785949707, max: 29.093475341796875}
          heading_deg: {p50: 0.36967235803604126, p95: 0.741266131401062}
          chatter: [11.806026948162538, 11.899327129912166, 1.3088388381815377]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.883750915527344, -173.7077178955078, -3.549251079559326]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 51
          divergence_ci95: [0.07657588582865321, 0.12860626269943648]
          rms_late_mm: {mean: 12.603779023901081, p50: 8.668804541230202, p95: 13.764734379947186, p99: 36.303242295980404}
          tilt_deg: {p95: 14.333239555358887, max: 73.68663787841797}
          heading_deg: {p50: 0.4360102117061615, p95: 65.99254608154297}
          chatter: [44.84114317780203, 39.40023067664686, 1.8814076917031841]
          sat_frac: {mean: 0.055071246634498076, max: 0.5537784695625305}
          margin_min: [-1038.7115478515625, -2522911.25, -41.601524353027344]
          bounds_hold: 0.021691973969631236
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.899327278137207, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.093475341796875
          tuned:
            chatter: [21.512331008911133, 22.644895553588867, 1.4852551221847534]
            sat_frac: 0.024579022079706192
            max_tilt_deg: 19.034584045410156
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 17.21 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.54x, 1.09x, 1.25x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 5.70 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.84x, 0.85x, 1.36x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 44 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '1 flights past 25 deg vs the paper''s 1 (only tuned 1,
        only paper 1: sign test p = 0.75, fails at <= 0.05); largest 77.12 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.77x, 1.87x, 1.17x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0312 vs paper 0.0182 + 0.02}
  gate_passed: true
