k: [1.8990429639816284, 5.269614219665527, 16.715797424316406, 13.22204303741455, 2.7069826126098633,
  2.372046947479248]
l: [0.88499915599823, 24.90995216369629, 2.329251527786255]
Ld: [3.380526304244995, 11.451061248779297, 0.9237992763519287, 2.6875650882720947, 7.9803385734558105,
  13.35482406616211]
a:
- [1.4405821561813354, 1.7714929580688477]
- [28.601634979248047, 13.763068199157715]
- [112.50977325439453, 22.461238861083984]
- [708.8162231445312, 61.30733871459961]
- [1.3359814882278442, 1.8952620029449463]
- [67.30520629882812, 17.031871795654297]
eps: 0.32453441619873047
lead: 1.0
cross: 0.48484519124031067
provenance:
  date: '2026-12-22T09:54:51+00:00'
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
  tune_lead: false
  tune_cross: true
  law: sat
  mode: reverse
  monitor: 0
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 0.6781012415885925
  loss_best: 0.594703197479248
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
  wall_s: 617.6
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
          rms_late_mm: {mean: 4.085470651489231, p50: 3.9202715270221233, p95: 6.515074870549142, p99: 8.104649195447562}
          tilt_deg: {p95: 10.025867176055907, max: 16.583513259887695}
          chatter: [0.06246509262564359, 0.1013152748637367, 0.01286971533227188]
          sat_frac: {mean: 0.024982194789117784, max: 0.5325869917869568}
          margin_min: [0.5070184469223022, 2.210660934448242, 0.774307370185852]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.06246509402990341, 0.10131527483463287, 0.012869715690612793]
            sat_frac: 0.02498219534754753
            max_tilt_deg: 16.583513259887695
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
          rms_late_mm: {mean: 4.105039939759081, p50: 3.9412179030478, p95: 6.539503228850663, p99: 8.137697950005531}
          tilt_deg: {p95: 10.025306892395019, max: 16.583213806152344}
          chatter: [0.062317186555446824, 0.10279853325482691, 0.01290716373569012]
          sat_frac: {mean: 0.02499000391253503, max: 0.5321871042251587}
          margin_min: [0.5066269636154175, 2.223459243774414, 0.7817360162734985]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.06231718882918358, 0.10279853641986847, 0.012907163240015507]
            sat_frac: 0.024990003556013107
            max_tilt_deg: 16.583213806152344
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
          rms_late_mm: {mean: 362.26939520565793, p50: 362.24766075611115, p95: 363.0063474178314, p99: 363.05503010749817}
          tilt_deg: {p95: 7.509923028945923, max: 7.853341579437256}
          chatter: [0.02228788094362244, 0.0213303738655668, 0.005304252807945886]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.8350534439086914, 24.15779685974121, 2.175070285797119]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.0222878810018301, 0.021330373361706734, 0.005304252728819847]
            sat_frac: 0.0
            max_tilt_deg: 7.853341579437256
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
          rms_late_mm: {mean: 362.28066333569586, p50: 362.2579723596573, p95: 363.0241855978966, p99: 363.07454735040665}
          tilt_deg: {p95: 7.49742248058319, max: 7.843273639678955}
          chatter: [0.02207077675848268, 0.02110528450793936, 0.005287789592330228]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.8349185585975647, 24.22831916809082, 2.1763994693756104]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.02207077667117119, 0.021105283871293068, 0.005287789739668369]
            sat_frac: 0.0
            max_tilt_deg: 7.843273639678955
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
          diverged: 104
          divergence_ci95: [0.1705465380866688, 0.2401251037487928]
          rms_late_mm: {mean: 9.284075006029989, p50: 8.813823107630014, p95: 14.279751665890217, p99: 18.55466404929758}
          tilt_deg: {p95: 12.15641541481018, max: 51.93014144897461}
          chatter: [11.553498666660458, 11.903580515992408, 2.441598410407702]
          sat_frac: {mean: 0.027212644251538257, max: 0.35425829887390137}
          margin_min: [-20.124467849731445, -1309.5133056640625, -11.57384967803955]
          bounds_hold: 0.0
        paired:
          flights: 366
          paper:
            chatter: [12.739575386047363, 12.792152404785156, 1.3323423862457275]
            sat_frac: 0.016542017459869385
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [11.27666187286377, 11.671314239501953, 2.401995897293091]
            sat_frac: 0.017162533476948738
            max_tilt_deg: 51.93014144897461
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
          diverged: 119
          divergence_ci95: [0.19791074746675236, 0.2709182981349466]
          rms_late_mm: {mean: 9.40359062005697, p50: 8.876778185367584, p95: 14.848368428647511, p99: 22.82471776008606}
          tilt_deg: {p95: 12.163073921203612, max: 25.117082595825195}
          chatter: [11.026600679975127, 11.304705803024254, 2.441315809582329]
          sat_frac: {mean: 0.026658039113492456, max: 0.3582566976547241}
          margin_min: [-4.923123836517334, -56.50679016113281, -5.984896659851074]
          bounds_hold: 0.0
        paired:
          flights: 334
          paper:
            chatter: [11.870647430419922, 11.968423843383789, 1.3171626329421997]
            sat_frac: 0.014227841049432755
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [10.659527778625488, 10.971158027648926, 2.3765342235565186]
            sat_frac: 0.014226645231246948
            max_tilt_deg: 17.216270446777344
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.58 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.97x, 0.74x, 1.27x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.85 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.67x, 0.61x, 1.85x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 104 vs paper 134 of 512}
    'scenario3: tilt': {passed: false, detail: 'max 51.93 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.89x, 0.91x, 1.80x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0172 vs paper 0.0165 + 0.02}
  gate_passed: false
