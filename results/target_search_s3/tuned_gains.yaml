k: [1.8639206886291504, 7.5325164794921875, 16.092939376831055, 10.903294563293457, 1.7393720149993896,
  2.8467001914978027]
l: [1.3522287607192993, 26.67731285095215, 2.0603106021881104]
Ld: [3.25982666015625, 5.981165885925293, 1.8366671800613403, 3.644848108291626, 8.021516799926758, 3.9357593059539795]
a:
- [0.7979815602302551, 1.3409634828567505]
- [32.190914154052734, 15.014935493469238]
- [110.67926025390625, 25.46249771118164]
- [686.463623046875, 62.970947265625]
- [0.9569402933120728, 1.3524326086044312]
- [32.48902893066406, 9.451348304748535]
eps: 0.3622141480445862
lead: [1.018330619873952, 1.423930270206232, 1.5014541534738282, 0.9351377859693685]
cross: 0.8954590290291803
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T16:40:52+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/target_search_s3/best.yaml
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
  loss_start: 0.876349151134491
  loss_best: 0.876349151134491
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
  wall_s: 6.1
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
          rms_late_mm: {mean: 2.538119386258586, p50: 2.4603535421192646, p95: 4.040734213776886, p99: 4.796515800990163}
          tilt_deg: {p95: 10.482185792922973, max: 17.193313598632812}
          heading_deg: {p50: 0.3182939291000366, p95: 0.5714282006025314}
          chatter: [0.09622681789915077, 0.1459029050747631, 0.012554615498629573]
          sat_frac: {mean: 0.024964233065475128, max: 0.5353858470916748}
          margin_min: [0.9904537200927734, 6.767333984375, 0.18101906776428223]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630451261997223, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.64344596862793
          tuned:
            chatter: [0.09622681885957718, 0.14590290188789368, 0.01255461573600769]
            sat_frac: 0.024964231997728348
            max_tilt_deg: 17.193313598632812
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
          rms_late_mm: {mean: 2.54461436281872, p50: 2.4621919728815556, p95: 4.0443629724904895, p99: 4.808172355405985}
          tilt_deg: {p95: 10.480901098251342, max: 17.19112777709961}
          heading_deg: {p50: 0.320382297039032, p95: 0.5838654160499572}
          chatter: [0.09613944729062496, 0.1465329792990815, 0.01258512494587194]
          sat_frac: {mean: 0.024973604224214796, max: 0.5333866477012634}
          margin_min: [0.9904129505157471, 6.834903717041016, 0.18822848796844482]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642913818359375
          tuned:
            chatter: [0.09613944590091705, 0.14653298258781433, 0.012585124932229519]
            sat_frac: 0.02497360296547413
            max_tilt_deg: 17.19112777709961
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
          rms_late_mm: {mean: 396.85027685482055, p50: 396.817147731781, p95: 397.30544686317444, p99: 397.34269231557846}
          tilt_deg: {p95: 5.029863095283508, max: 5.190988063812256}
          heading_deg: {p50: 6.558873176574707, p95: 6.560515570640564}
          chatter: [0.025530527651426382, 0.027752060876082396, 0.003999771969574795]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.3357436656951904, 25.303319931030273, 1.7146600484848022]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.025530528277158737, 0.027752060443162918, 0.003999771550297737]
            sat_frac: 0.0
            max_tilt_deg: 5.190988063812256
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
          rms_late_mm: {mean: 396.8518529436551, p50: 396.81872725486755, p95: 397.30814695358276, p99: 397.3454374074936}
          tilt_deg: {p95: 5.026019740104675, max: 5.185413360595703}
          heading_deg: {p50: 6.558874130249023, p95: 6.56051778793335}
          chatter: [0.025400669324881164, 0.02761537847982254, 0.003999011305950262]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.3357517719268799, 25.311336517333984, 1.7143776416778564]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.025400668382644653, 0.02761537954211235, 0.003999011591076851]
            sat_frac: 0.0
            max_tilt_deg: 5.185413360595703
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
          diverged: 25
          divergence_ci95: [0.033289430544156826, 0.07108655145578816]
          rms_late_mm: {mean: 9.932814552725983, p50: 8.929087780416012, p95: 14.151689503341911, p99: 39.882924929261186}
          tilt_deg: {p95: 13.867918586730957, max: 53.707611083984375}
          heading_deg: {p50: 0.49041852355003357, p95: 59.744129943847625}
          chatter: [20.78881436843402, 23.46279482479213, 1.8571777911034453]
          sat_frac: {mean: 0.05780849866645537, max: 0.5373850464820862}
          margin_min: [-23.535690307617188, -982.668701171875, -6.745673179626465]
          bounds_hold: 0.012320328542094456
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734399795532227, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [20.435129165649414, 23.197114944458008, 1.4871454238891602]
            sat_frac: 0.028209879994392395
            max_tilt_deg: 20.199338912963867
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
          diverged: 26
          divergence_ci95: [0.03488718106757213, 0.07336596118345534]
          rms_late_mm: {mean: 10.83295790185393, p50: 8.864225819706917, p95: 13.877390651032329, p99: 42.51941926777363}
          tilt_deg: {p95: 14.069543361663818, max: 74.24537658691406}
          heading_deg: {p50: 0.46273496747016907, p95: 65.89641952514648}
          chatter: [21.341236395109828, 23.705741395675595, 1.8541491951471494]
          sat_frac: {mean: 0.05379165166896986, max: 0.5501798987388611}
          margin_min: [-157.82594299316406, -156533.703125, -18.46580696105957]
          bounds_hold: 0.01646090534979424
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.89932632446289, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [19.574756622314453, 22.035648345947266, 1.4175114631652832]
            sat_frac: 0.02263258956372738
            max_tilt_deg: 19.138134002685547
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 17.19 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.49x, 1.07x, 1.24x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 5.19 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.77x, 0.79x, 1.39x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 25 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 1 (only tuned 0,
        only paper 1: sign test p = 1, fails at <= 0.05); largest 20.20 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.61x, 1.82x, 1.12x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0282 vs paper 0.0182 + 0.02}
  gate_passed: true
