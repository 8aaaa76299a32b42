k: [1.9356353282928467, 6.713751316070557, 16.00794792175293, 9.539555549621582, 2.2569398880004883, 2.7568299770355225]
l: [1.1418083906173706, 20.12589454650879, 2.18320631980896]
Ld: [2.920740842819214, 5.246086597442627, 1.5890717506408691, 2.86407208442688, 6.280311584472656, 4.820850372314453]
a:
- [0.9177612066268921, 1.2241239547729492]
- [31.05805015563965, 13.311870574951172]
- [95.12959289550781, 27.227821350097656]
- [612.5398559570312, 72.12748718261719]
- [0.9993594288825989, 1.357210397720337]
- [37.21854782104492, 8.191460609436035]
eps: 0.41304028034210205
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T12:01:13+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_rho_adam/step10.yaml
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
  gate_scenario: []
  train_flights: [1073741824, 1073741826]
  validation_flights: [0, 512]
  steps: 1
  best_step: 0
  loss_start: 0.642959713935852
  loss_best: 0.642959713935852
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
  wall_s: 44.6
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
          rms_late_mm: {mean: 3.59832030085272, p50: 3.486101282760501, p95: 6.0094749089330435, p99: 7.209220607765015}
          tilt_deg: {p95: 10.251294708251953, max: 16.694175720214844}
          heading_deg: {p50: 0.2382470965385437, p95: 0.4316276177763939}
          chatter: [0.05345479521929519, 0.1103992217394989, 0.013454622084282164]
          sat_frac: {mean: 0.025170400656861602, max: 0.5249900221824646}
          margin_min: [0.7428052425384521, -0.9272079467773438, 0.3996145725250244]
          bounds_hold: 0.9921875
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630451261997223, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.64344596862793
          tuned:
            chatter: [0.053454793989658356, 0.11039922386407852, 0.013454621657729149]
            sat_frac: 0.025170400738716125
            max_tilt_deg: 16.694175720214844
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
          rms_late_mm: {mean: 3.62179157718856, p50: 3.497238038107753, p95: 6.039310619235038, p99: 7.256683860905465}
          tilt_deg: {p95: 10.250466108322144, max: 16.694326400756836}
          heading_deg: {p50: 0.23931116610765457, p95: 0.438033826649189}
          chatter: [0.05342256243238808, 0.11303763078467455, 0.013516687366973201]
          sat_frac: {mean: 0.025212571199517697, max: 0.5253898501396179}
          margin_min: [0.7435433268547058, -0.8468971252441406, 0.41426682472229004]
          bounds_hold: 0.994140625
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642913818359375
          tuned:
            chatter: [0.05342256277799606, 0.11303763091564178, 0.013516687788069248]
            sat_frac: 0.025212571024894714
            max_tilt_deg: 16.694326400756836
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
          rms_late_mm: {mean: 381.3147976761684, p50: 381.27918541431427, p95: 381.8386361002922, p99: 381.87124341726303}
          tilt_deg: {p95: 6.44016044139862, max: 6.604228973388672}
          heading_deg: {p50: 6.360189199447632, p95: 6.361302995681763}
          chatter: [0.01809296987084963, 0.019023393904717523, 0.0051110720060023596]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.121935486793518, 17.844104766845703, 1.9232982397079468]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.018092969432473183, 0.019023392349481583, 0.005111072212457657]
            sat_frac: 0.0
            max_tilt_deg: 6.604228973388672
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
          rms_late_mm: {mean: 381.3186421757564, p50: 381.28282129764557, p95: 381.84380680322647, p99: 381.8773865699768}
          tilt_deg: {p95: 6.4322288751602175, max: 6.596635818481445}
          heading_deg: {p50: 6.3601906299591064, p95: 6.361308073997497}
          chatter: [0.017988867819440202, 0.018825698625732912, 0.005113194506520813]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.1219362020492554, 17.819435119628906, 1.9225594997406006]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.017988868057727814, 0.018825698643922806, 0.0051131946966052055]
            sat_frac: 0.0
            max_tilt_deg: 6.596635818481445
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
          diverged: 24
          divergence_ci95: [0.03169946068599385, 0.06879936106286863]
          rms_late_mm: {mean: 12.05440395946813, p50: 9.422333911061287, p95: 14.559144480153916, p99: 66.46801430731978}
          tilt_deg: {p95: 12.621195793151854, max: 58.372093200683594}
          heading_deg: {p50: 0.2836890369653702, p95: 57.815513038635245}
          chatter: [14.413478690092681, 15.007199042156094, 1.8087081154350375]
          sat_frac: {mean: 0.03696062541223268, max: 0.5381847023963928}
          margin_min: [-15.609330177307129, -394.8294982910156, -5.480205535888672]
          bounds_hold: 0.036885245901639344
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734399795532227, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [14.07655143737793, 14.683636665344238, 1.4776747226715088]
            sat_frac: 0.011044260114431381
            max_tilt_deg: 16.9615421295166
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
          diverged: 35
          divergence_ci95: [0.04956008434673709, 0.09358750016403278]
          rms_late_mm: {mean: 13.605154106740994, p50: 9.386931546032429, p95: 14.605462364852427, p99: 107.36037015914975}
          tilt_deg: {p95: 12.879178047180174, max: 77.61103820800781}
          heading_deg: {p50: 0.28356078267097473, p95: 64.8458297729492}
          chatter: [29.13031432513671, 24.87252256805292, 1.8140752136832263]
          sat_frac: {mean: 0.03710968420104723, max: 0.5413834452629089}
          margin_min: [-555.4696655273438, -4266279.5, -17.94725227355957]
          bounds_hold: 0.04821802935010482
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.89932632446289, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [13.852235794067383, 14.402592658996582, 1.4292445182800293]
            sat_frac: 0.010562343522906303
            max_tilt_deg: 16.959617614746094
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 16.69 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.83x, 0.81x, 1.33x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: false, detail: hold on 99.22 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 6.60 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.54x, 0.54x, 1.78x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 24 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 1 (only tuned 0,
        only paper 1: sign test p = 1, fails at <= 0.05); largest 16.96 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.11x, 1.15x, 1.12x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0110 vs paper 0.0182 + 0.02}
  gate_passed: false
