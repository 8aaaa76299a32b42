k: [1.9749257564544678, 6.783953666687012, 19.924949645996094, 8.960442543029785, 2.669522285461426, 3.3216233253479004]
l: [1.147775411605835, 21.719558715820312, 2.632265329360962]
Ld: [3.59568190574646, 6.547965049743652, 1.5095694065093994, 3.2044739723205566, 6.877876281738281, 5.71028995513916]
a:
- [0.9483623504638672, 1.1963956356048584]
- [30.656461715698242, 13.747139930725098]
- [104.64889526367188, 24.441932678222656]
- [627.4031982421875, 68.25312805175781]
- [1.0463942289352417, 1.320448398590088]
- [38.71974563598633, 8.062485694885254]
eps: 0.36074888706207275
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T12:15:18+00:00'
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
  combine: log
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
  loss_start: 1.1988838911056519
  loss_best: -0.28065988421440125
  monitor_flights: [1610612736, 1610612768]
  monitor_loss_start: 0.3276059031486511
  monitor_loss_best: -0.038560234010219574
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
    combine: log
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
  wall_s: 188.6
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
          rms_late_mm: {mean: 2.5359916007801075, p50: 2.4393346393480897, p95: 4.2391602182760835, p99: 5.105423373170195}
          tilt_deg: {p95: 10.379278802871703, max: 16.71329689025879}
          heading_deg: {p50: 0.15170584619045258, p95: 0.27342613190412524}
          chatter: [0.07893702456203755, 0.1335285244276747, 0.014725696853020054]
          sat_frac: {mean: 0.025088402069741278, max: 0.526989221572876}
          margin_min: [0.7857272624969482, 0.35779762268066406, 0.8441659212112427]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630451261997223, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.64344596862793
          tuned:
            chatter: [0.07893702387809753, 0.13352851569652557, 0.014725696295499802]
            sat_frac: 0.02508840151131153
            max_tilt_deg: 16.71329689025879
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
          rms_late_mm: {mean: 2.548188687228503, p50: 2.4453388759866357, p95: 4.253077716566622, p99: 5.127380220219491}
          tilt_deg: {p95: 10.378384971618651, max: 16.712284088134766}
          heading_deg: {p50: 0.15232767164707184, p95: 0.2770989254117012}
          chatter: [0.07887466576357838, 0.1354716467030812, 0.014779271255065396]
          sat_frac: {mean: 0.025105582928517833, max: 0.526989221572876}
          margin_min: [0.7859052419662476, 0.45081329345703125, 0.8589978218078613]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642913818359375
          tuned:
            chatter: [0.07887466996908188, 0.1354716420173645, 0.014779271557927132]
            sat_frac: 0.025105582550168037
            max_tilt_deg: 16.712284088134766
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
          rms_late_mm: {mean: 377.5911213015206, p50: 377.5661885738373, p95: 377.9492452740669, p99: 377.975073158741}
          tilt_deg: {p95: 6.112167477607727, max: 6.366999626159668}
          heading_deg: {p50: 6.226776361465454, p95: 6.227449369430542}
          chatter: [0.020421431008799118, 0.022056885736674303, 0.005640308125293814]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.122041940689087, 18.923120498657227, 2.2534611225128174]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.020421430468559265, 0.022056885063648224, 0.0056403083726763725]
            sat_frac: 0.0
            max_tilt_deg: 6.366999626159668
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
          rms_late_mm: {mean: 377.59527331218123, p50: 377.57018208503723, p95: 377.95509546995163, p99: 377.98118621110916}
          tilt_deg: {p95: 6.10460638999939, max: 6.359526634216309}
          heading_deg: {p50: 6.226777791976929, p95: 6.227452874183655}
          chatter: [0.020342149306088686, 0.021866964119908516, 0.005643618055728439]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.1220566034317017, 18.880970001220703, 2.2525742053985596]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.0203421488404274, 0.02186696231365204, 0.005643618293106556]
            sat_frac: 0.0
            max_tilt_deg: 6.359526634216309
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
          diverged: 39
          divergence_ci95: [0.05621959838153939, 0.10243662713356044]
          rms_late_mm: {mean: 11.080422075898495, p50: 8.65226797759533, p95: 13.608421199023724, p99: 55.110844224691235}
          tilt_deg: {p95: 13.24067211151123, max: 68.84391021728516}
          heading_deg: {p50: 0.23936519026756287, p95: 60.35351409912104}
          chatter: [17.045235381822, 17.88472083759106, 2.269009733804941]
          sat_frac: {mean: 0.04722170322054473, max: 0.5357856750488281}
          margin_min: [-92.79389190673828, -29347.083984375, -21.536327362060547]
          bounds_hold: 0.04439746300211417
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734399795532227, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [16.49765968322754, 17.471221923828125, 1.9071946144104004]
            sat_frac: 0.01887393184006214
            max_tilt_deg: 18.12590980529785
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
          diverged: 57
          divergence_ci95: [0.08692533695448598, 0.14151977308009867]
          rms_late_mm: {mean: 10.724947164039856, p50: 8.66409856826067, p95: 13.60987117514014, p99: 51.6914120316504}
          tilt_deg: {p95: 13.362964153289791, max: 69.12938690185547}
          heading_deg: {p50: 0.23339983820915222, p95: 66.79586257934554}
          chatter: [17.541597385196894, 17.94005889892578, 2.254258367517492]
          sat_frac: {mean: 0.045134473522449585, max: 0.5509796142578125}
          margin_min: [-145.67747497558594, -141516.203125, -32.868160247802734]
          bounds_hold: 0.05714285714285714
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.89932632446289, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [16.073394775390625, 16.919328689575195, 1.8447023630142212]
            sat_frac: 0.016789766028523445
            max_tilt_deg: 17.490140914916992
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 16.71 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.22x, 0.98x, 1.46x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 6.37 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.61x, 0.63x, 1.96x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 39 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 1 (only tuned 0,
        only paper 1: sign test p = 1, fails at <= 0.05); largest 18.13 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.30x, 1.37x, 1.44x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0189 vs paper 0.0182 + 0.02}
  gate_passed: true
