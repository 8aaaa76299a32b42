k: [2.0947415828704834, 7.1399149894714355, 15.900912284851074, 10.475076675415039, 2.0529963970184326,
  2.5305392742156982]
l: [1.2129513025283813, 21.86003875732422, 2.00471568107605]
Ld: [3.080650806427002, 5.725507736206055, 1.6766878366470337, 3.06813383102417, 6.897702217102051, 4.382157802581787]
a:
- [0.9058426022529602, 1.2009257078170776]
- [33.10626983642578, 12.506275177001953]
- [100.30765533447266, 26.36003875732422]
- [672.081298828125, 65.81000518798828]
- [1.00227689743042, 1.3502144813537598]
- [37.46006774902344, 7.9676103591918945]
eps: 0.4017103910446167
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T11:57:20+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_rho_adam/step5.yaml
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
  loss_start: 0.7227500677108765
  loss_best: 0.7227500677108765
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
  wall_s: 78.7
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
          rms_late_mm: {mean: 3.1454322102035803, p50: 3.0282121151685715, p95: 5.102679110132158, p99: 6.016570110805333}
          tilt_deg: {p95: 10.270257806777952, max: 16.854209899902344}
          heading_deg: {p50: 0.2811926156282425, p95: 0.5073192358016968}
          chatter: [0.06329468427793472, 0.11131202418619068, 0.013344509154194384]
          sat_frac: {mean: 0.0251251061745279, max: 0.5205917358398438}
          margin_min: [0.8370503783226013, 1.2711467742919922, 0.18674755096435547]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630451261997223, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.64344596862793
          tuned:
            chatter: [0.0632946789264679, 0.11131202429533005, 0.013344509527087212]
            sat_frac: 0.025125106796622276
            max_tilt_deg: 16.854209899902344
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
          rms_late_mm: {mean: 3.1598674256656523, p50: 3.039884031750262, p95: 5.123635963536799, p99: 6.062082862481474}
          tilt_deg: {p95: 10.270264148712156, max: 16.85445213317871}
          heading_deg: {p50: 0.2827378511428833, p95: 0.5164616942405701}
          chatter: [0.06324016646613018, 0.11271392872004071, 0.013384356413553178]
          sat_frac: {mean: 0.0250993352929072, max: 0.5205917358398438}
          margin_min: [0.8366274833679199, 1.3348579406738281, 0.1991715431213379]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642913818359375
          tuned:
            chatter: [0.0632401704788208, 0.11271393299102783, 0.01338435709476471]
            sat_frac: 0.025099335238337517
            max_tilt_deg: 16.85445213317871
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
          rms_late_mm: {mean: 378.3572144457139, p50: 378.32024693489075, p95: 378.8794621825218, p99: 378.91070425510406}
          tilt_deg: {p95: 6.826144909858703, max: 6.992995738983154}
          heading_deg: {p50: 6.360799551010132, p95: 6.362216186523438}
          chatter: [0.02137560604751343, 0.020305798996560043, 0.005413477864749439]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.1919413805007935, 19.505596160888672, 1.71629798412323]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.021375607699155807, 0.020305797457695007, 0.00541347824037075]
            sat_frac: 0.0
            max_tilt_deg: 6.992995738983154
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
          rms_late_mm: {mean: 378.36019770475104, p50: 378.32319736480713, p95: 378.8834676146507, p99: 378.915131688118}
          tilt_deg: {p95: 6.818027138710022, max: 6.9845476150512695}
          heading_deg: {p50: 6.360802173614502, p95: 6.362219333648682}
          chatter: [0.02127752859450993, 0.020161414769972907, 0.0054144902342159185]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.1919454336166382, 19.464357376098633, 1.7155287265777588]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.021277528256177902, 0.02016141638159752, 0.0054144905880093575]
            sat_frac: 0.0
            max_tilt_deg: 6.9845476150512695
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
          diverged: 32
          divergence_ci95: [0.04461659649349124, 0.08689950726403116]
          rms_late_mm: {mean: 10.148238819965627, p50: 9.163644164800644, p95: 14.02089204639196, p99: 47.11364958435295}
          tilt_deg: {p95: 12.615473175048812, max: 52.47747802734375}
          heading_deg: {p50: 0.3418511897325516, p95: 54.74024467468259}
          chatter: [17.322687512636186, 18.136170957485835, 1.7315887607634068]
          sat_frac: {mean: 0.039659136281503984, max: 0.5381847023963928}
          margin_min: [-6.074536323547363, -81.34185791015625, -5.827245712280273]
          bounds_hold: 0.022916666666666665
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734399795532227, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [16.981060028076172, 17.819982528686523, 1.4115108251571655]
            sat_frac: 0.01478244736790657
            max_tilt_deg: 17.11256217956543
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
          diverged: 45
          divergence_ci95: [0.06633416349299745, 0.11558502352859731]
          rms_late_mm: {mean: 10.254981325803687, p50: 9.191949851810932, p95: 14.09664126113057, p99: 47.27341137826436}
          tilt_deg: {p95: 12.631625652313232, max: 60.253047943115234}
          heading_deg: {p50: 0.34305110573768616, p95: 57.81476020812988}
          chatter: [16.975379531337566, 17.689013251400606, 1.7257521818740975]
          sat_frac: {mean: 0.038335843243071814, max: 0.544582188129425}
          margin_min: [-26.65813636779785, -1203.6005859375, -5.992216110229492]
          bounds_hold: 0.02569593147751606
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.89932632446289, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [16.597700119018555, 17.339345932006836, 1.3594372272491455]
            sat_frac: 0.01349489577114582
            max_tilt_deg: 17.109590530395508
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 16.85 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.98x, 0.82x, 1.32x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 6.99 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.64x, 0.58x, 1.89x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 32 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 1 (only tuned 0,
        only paper 1: sign test p = 1, fails at <= 0.05); largest 17.11 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.34x, 1.40x, 1.07x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0148 vs paper 0.0182 + 0.02}
  gate_passed: true
