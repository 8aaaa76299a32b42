k: [1.6693679094314575, 6.401459693908691, 17.715723037719727, 12.684717178344727, 1.9332307577133179,
  2.569387912750244]
l: [1.0672595500946045, 23.372671127319336, 2.533756732940674]
Ld: [3.1402902603149414, 5.2337517738342285, 2.4129910469055176, 4.740265846252441, 5.728228569030762,
  7.243032455444336]
a:
- [1.7799936532974243, 1.9449689388275146]
- [21.52812957763672, 7.348988056182861]
- [80.03564453125, 18.267778396606445]
- [475.8896179199219, 53.803199768066406]
- [2.2035255432128906, 1.5263597965240479]
- [48.9578857421875, 6.459710121154785]
eps: 0.3217461407184601
lead: 1.0
provenance:
  date: '2026-12-21T23:22:53+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: /tmp/tl145/tree/tuning/default_uncertainty.yaml
  vary: []
  init: paper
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
  max_chatter: 1000.0
  chatter_margin: 0.1
  w_chatter: 10.0
  max_saturation: 0.02
  saturation_margin: 0.5
  w_saturation: 10.0
  tune_filters: true
  tune_lead: false
  law: sat
  mode: reverse
  validate: 512
  gate_scenario: []
  train_flights: [1073741824, 1073741832]
  validation_flights: [0, 512]
  steps: 60
  best_step: 59
  loss_start: 2.9715590476989746
  loss_best: 0.6275672316551208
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
    max_chatter: 1000.0
    chatter_margin: 0.1
    w_chatter: 10.0
    max_saturation: 0.02
    saturation_margin: 0.5
    w_saturation: 10.0
    smoothing: {tilt_tau: 0.004, bound_rel: 0.002, sat_width: 0.5}
  wall_s: 597.3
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
          rms_late_mm: {mean: 4.416684103944135, p50: 4.276140825822949, p95: 6.785499234683812, p99: 8.622747091576453}
          tilt_deg: {p95: 10.632165718078614, max: 16.763633728027344}
          chatter: [0.09528939762094524, 0.1461997076694388, 0.024412612881860696]
          sat_frac: {mean: 0.02500484157826577, max: 0.5257896780967712}
          margin_min: [0.6841099262237549, 4.273609161376953, 0.8372002840042114]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.643461227416992
          tuned:
            chatter: [0.09528939425945282, 0.14619970321655273, 0.0244126133620739]
            sat_frac: 0.02500484138727188
            max_tilt_deg: 16.763633728027344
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
          rms_late_mm: {mean: 4.439655248233976, p50: 4.297418287023902, p95: 6.87011033296585, p99: 8.664265209808942}
          tilt_deg: {p95: 10.596206521987915, max: 16.763111114501953}
          chatter: [0.0928879952407442, 0.14862731352332048, 0.024507210644515]
          sat_frac: {mean: 0.024998594304634025, max: 0.5213914513587952}
          margin_min: [0.6839293241500854, 4.420265197753906, 0.8541269302368164]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432603299617767, 0.1409846842288971, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.642921447753906
          tuned:
            chatter: [0.0928879976272583, 0.14862731099128723, 0.02450720965862274]
            sat_frac: 0.02499859407544136
            max_tilt_deg: 16.763111114501953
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
          rms_late_mm: {mean: 333.69072095956653, p50: 333.66169035434723, p95: 334.88268107175827, p99: 335.0350669026375}
          tilt_deg: {p95: 10.90213851928711, max: 11.724798202514648}
          chatter: [0.06344174570403993, 0.059293728627380915, 0.020623712131055072]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9483201503753662, 17.242137908935547, 1.850233554840088]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.06344174593687057, 0.059293728321790695, 0.020623711869120598]
            sat_frac: 0.0
            max_tilt_deg: 11.724798202514648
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
          rms_late_mm: {mean: 333.71947408886626, p50: 333.6852192878723, p95: 334.91904735565186, p99: 335.07794588804245}
          tilt_deg: {p95: 10.852370834350586, max: 11.917845726013184}
          chatter: [0.06081231767166173, 0.05917981138918549, 0.02051491768361302]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [0.9487085938453674, 16.726696014404297, 1.8715400695800781]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.060812320560216904, 0.05917981266975403, 0.020514916628599167]
            sat_frac: 0.0
            max_tilt_deg: 11.917845726013184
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
          diverged: 105
          divergence_ci95: [0.17236254474087015, 0.24218625734567395]
          rms_late_mm: {mean: 9.482124163048384, p50: 9.141526184976101, p95: 14.517700020223856, p99: 16.618436090648174}
          tilt_deg: {p95: 13.697837734222412, max: 18.01603126525879}
          chatter: [12.528260889451685, 13.657863044035816, 1.8588372369363209]
          sat_frac: {mean: 0.0284171341220489, max: 0.3606557250022888}
          margin_min: [-1.6012485027313232, -21.55296516418457, -5.02934455871582]
          bounds_hold: 0.08845208845208845
        paired:
          flights: 375
          paper:
            chatter: [12.682140350341797, 12.73527717590332, 1.3256691694259644]
            sat_frac: 0.018010927364230156
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [12.381141662597656, 13.548589706420898, 1.8495763540267944]
            sat_frac: 0.021164866164326668
            max_tilt_deg: 18.01603126525879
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
          diverged: 134
          divergence_ci95: [0.225518645748377, 0.30146780361955927]
          rms_late_mm: {mean: 9.43235242763958, p50: 9.109640028327703, p95: 14.260054286569353, p99: 16.379445325583237}
          tilt_deg: {p95: 13.45765652656555, max: 17.345867156982422}
          chatter: [11.88738838326994, 12.770339053774636, 1.8525406861746754]
          sat_frac: {mean: 0.024891630623233383, max: 0.37704917788505554}
          margin_min: [-1.5840306282043457, -28.65614891052246, -4.775144577026367]
          bounds_hold: 0.13756613756613756
        paired:
          flights: 340
          paper:
            chatter: [11.804634094238281, 11.900345802307129, 1.308584451675415]
            sat_frac: 0.015396193601191044
            max_tilt_deg: 29.08015251159668
          tuned:
            chatter: [11.685677528381348, 12.586854934692383, 1.826408863067627]
            sat_frac: 0.017327185720205307
            max_tilt_deg: 17.345867156982422
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: 'max 16.76 deg, limit 25 (the larger of 25 and the paper''s
        16.64)'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.48x, 1.07x, 2.41x the paper''s, limit 1000x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: 'max 11.72 deg, limit 25 (the larger of 25 and the paper''s
        6.02)'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 1.90x, 1.69x, 7.18x the paper''s, limit 1000x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 105 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: 'max 18.02 deg, limit 31.9 (the larger of 25 and the paper''s
        31.90)'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 0.98x, 1.06x, 1.40x the paper''s, limit 1000x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0212 vs paper 0.0180 + 0.02}
  gate_passed: true
