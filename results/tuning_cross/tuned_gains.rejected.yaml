k: [1.9640394449234009, 5.480945587158203, 17.887460708618164, 7.647180557250977, 2.375210762023926, 2.6919443607330322]
l: [0.8895630836486816, 27.244770050048828, 2.560495615005493]
Ld: [3.223073959350586, 11.288610458374023, 0.9461103677749634, 2.7409677505493164, 7.748476982116699,
  11.934980392456055]
a:
- [1.3468468189239502, 1.6710280179977417]
- [45.250282287597656, 20.091888427734375]
- [143.98263549804688, 29.22986602783203]
- [909.4183349609375, 86.47637939453125]
- [1.2400424480438232, 1.7383880615234375]
- [42.853485107421875, 9.9971923828125]
eps: 0.3595735430717468
lead: 1.0400714874267578
cross: 0.4201127886772156
provenance:
  date: '2026-12-22T09:37:22+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_cross/start.yaml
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
  tune_lead: true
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
  loss_start: 8.888259887695312
  loss_best: 0.5949556231498718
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
  wall_s: 620.7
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
          rms_late_mm: {mean: 4.188585555766622, p50: 4.0440340526402, p95: 6.70127219054848, p99: 8.135585989803076}
          tilt_deg: {p95: 10.034833669662476, max: 16.553728103637695}
          chatter: [0.06157968580373563, 0.1011216935585253, 0.012752469223414664]
          sat_frac: {mean: 0.0249548618485278, max: 0.5325869917869568}
          margin_min: [0.5019217729568481, 4.680891036987305, 0.9884922504425049]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.061579685658216476, 0.1011216938495636, 0.012752468697726727]
            sat_frac: 0.024954861029982567
            max_tilt_deg: 16.553728103637695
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
          rms_late_mm: {mean: 4.206012985378038, p50: 4.06000972725451, p95: 6.745877373032272, p99: 8.208812018856406}
          tilt_deg: {p95: 10.033919620513915, max: 16.553762435913086}
          chatter: [0.06148618567385711, 0.10259614256210625, 0.012788517155058798]
          sat_frac: {mean: 0.024982194479889586, max: 0.5321871042251587}
          margin_min: [0.5010696053504944, 4.719566345214844, 0.9950706958770752]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.06148618459701538, 0.10259614139795303, 0.012788517400622368]
            sat_frac: 0.024982193484902382
            max_tilt_deg: 16.553762435913086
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
          rms_late_mm: {mean: 362.64412966556847, p50: 362.62233555316925, p95: 363.39625269174576, p99: 363.46017152071}
          tilt_deg: {p95: 7.240045332908631, max: 7.3128275871276855}
          chatter: [0.022281506800936768, 0.022728985246430966, 0.005279763115140668]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.840422511100769, 26.635530471801758, 2.4471006393432617]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.022281505167484283, 0.02272898517549038, 0.005279763136059046]
            sat_frac: 0.0
            max_tilt_deg: 7.3128275871276855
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
          rms_late_mm: {mean: 362.65185388037935, p50: 362.62960731983185, p95: 363.40772807598114, p99: 363.47342133522034}
          tilt_deg: {p95: 7.230115842819214, max: 7.303504943847656}
          chatter: [0.022171278465975774, 0.022527195356815355, 0.005273655677228817]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.8403308987617493, 26.65074920654297, 2.4469070434570312]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.022171277552843094, 0.022527195513248444, 0.005273655988276005]
            sat_frac: 0.0
            max_tilt_deg: 7.303504943847656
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
          diverged: 100
          divergence_ci95: [0.16329511493256677, 0.23186788589856488]
          rms_late_mm: {mean: 9.38841168773225, p50: 8.82214680314064, p95: 14.098995365202427, p99: 19.789514616131783}
          tilt_deg: {p95: 12.180818605422973, max: 61.995399475097656}
          chatter: [11.882028628321526, 11.982221876533286, 2.4086912456646705]
          sat_frac: {mean: 0.02763069513959141, max: 0.353058785200119}
          margin_min: [-63.58447265625, -4188.345703125, -36.94264602661133]
          bounds_hold: 0.0
        paired:
          flights: 368
          paper:
            chatter: [12.721795082092285, 12.771783828735352, 1.3298640251159668]
            sat_frac: 0.017336543649435043
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [11.605927467346191, 11.74692440032959, 2.369460344314575]
            sat_frac: 0.017933044582605362
            max_tilt_deg: 61.995399475097656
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
          diverged: 116
          divergence_ci95: [0.19241737281296725, 0.2647801920354842]
          rms_late_mm: {mean: 9.317589963720453, p50: 8.802182506769896, p95: 14.607177581638098, p99: 21.230353415012367}
          tilt_deg: {p95: 12.070570230484009, max: 17.904714584350586}
          chatter: [11.358869934322858, 11.418226000034448, 2.4077659481101565]
          sat_frac: {mean: 0.026319774951917504, max: 0.35865652561187744}
          margin_min: [-4.833069801330566, -21.675052642822266, -6.159527778625488]
          bounds_hold: 0.0
        paired:
          flights: 335
          paper:
            chatter: [11.86545467376709, 11.962162017822266, 1.3161636590957642]
            sat_frac: 0.014367983676493168
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [11.006817817687988, 11.089995384216309, 2.346519708633423]
            sat_frac: 0.014438402839004993
            max_tilt_deg: 17.904714584350586
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.55 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 0.96x, 0.74x, 1.26x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 7.31 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.67x, 0.65x, 1.84x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 100 vs paper 134 of 512}
    'scenario3: tilt': {passed: false, detail: 'max 62.00 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.91x, 0.92x, 1.78x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0179 vs paper 0.0173 + 0.02}
  gate_passed: false
