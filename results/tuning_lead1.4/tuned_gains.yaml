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
lead: [1.0, 1.4, 1.4, 1.0]
cross: 1.003851075345692
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
provenance:
  date: '2026-12-24T23:11:19+00:00'
  version: 0.1.0
  scenario: [scenario1, scenario2, scenario3]
  spec: tuning/default_uncertainty.yaml
  vary: []
  init: results/tuning_lead1.4/blend.yaml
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
  loss_start: 0.8914563059806824
  loss_best: 0.8914563059806824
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
  wall_s: 8.0
  validation:
    scenario1:
      sat:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.047008986726723, p50: 8.670508861541748, p95: 14.004043117165562, p99: 15.242387913167477}
          tilt_deg: {p95: 10.176102066040038, max: 16.64346694946289}
          heading_deg: {p50: 0.40514735877513885, p95: 0.7247425317764282}
          chatter: [0.06446881524607306, 0.13630452758661704, 0.010110765052559145]
          sat_frac: {mean: 0.024914252828239114, max: 0.5197920799255371}
          margin_min: [0.6013331413269043, 1.1752796173095703, 0.18298053741455078]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.0835917972353855, p50: 2.9444812098518014, p95: 5.141678103245794, p99: 6.053744978271422}
          tilt_deg: {p95: 10.349686861038206, max: 16.682174682617188}
          heading_deg: {p50: 0.2985934168100357, p95: 0.5370504260063171}
          chatter: [0.089518006236176, 0.1361047649406828, 0.012005008587948396]
          sat_frac: {mean: 0.025024365048011532, max: 0.5301879048347473}
          margin_min: [0.9936977624893188, 4.018245697021484, 0.22627174854278564]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06446881592273712, 0.13630452752113342, 0.0101107656955719]
            sat_frac: 0.024914253503084183
            max_tilt_deg: 16.64346694946289
          tuned:
            chatter: [0.08951801061630249, 0.1361047625541687, 0.01200500875711441]
            sat_frac: 0.02502436563372612
            max_tilt_deg: 16.682174682617188
          tilted: {limit_deg: 25.0, paper: 0, tuned: 0, only_paper: 0, only_tuned: 0}
      tanh:
        paper:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 9.156713322227006, p50: 8.736761752516031, p95: 14.3020783085376, p99: 15.706775039434431}
          tilt_deg: {p95: 10.174850702285765, max: 16.64289665222168}
          heading_deg: {p50: 0.40896645188331604, p95: 0.7467407643795013}
          chatter: [0.06432604952715337, 0.14098466104769614, 0.01025157779622532]
          sat_frac: {mean: 0.02486349187347514, max: 0.5197920799255371}
          margin_min: [0.6011763215065002, 1.314096450805664, 0.20025765895843506]
          bounds_hold: 1.0
        tuned:
          flights: 512
          diverged: 0
          divergence_ci95: [0.0, 0.007446975722882739]
          rms_late_mm: {mean: 3.0949409770073544, p50: 2.9488200088962913, p95: 5.189203214831649, p99: 6.075559379532931}
          tilt_deg: {p95: 10.347077226638794, max: 16.680639266967773}
          heading_deg: {p50: 0.30051174759864807, p95: 0.5483496129512787}
          chatter: [0.0894386173968087, 0.13718950695329113, 0.012038812854370917]
          sat_frac: {mean: 0.025035298454895383, max: 0.529788076877594}
          margin_min: [0.9937304258346558, 4.078948974609375, 0.23636877536773682]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.06432604789733887, 0.1409846544265747, 0.010251577943563461]
            sat_frac: 0.02486349269747734
            max_tilt_deg: 16.64289665222168
          tuned:
            chatter: [0.08943861722946167, 0.13718950748443604, 0.012038812041282654]
            sat_frac: 0.025035297498106956
            max_tilt_deg: 16.680639266967773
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
          rms_late_mm: {mean: 392.96384900808334, p50: 392.91156828403473, p95: 393.5155615210533, p99: 393.6204454302788}
          tilt_deg: {p95: 5.4211430311203, max: 5.510116100311279}
          heading_deg: {p50: 6.662797212600708, p95: 6.663964653015137}
          chatter: [0.028405389140971238, 0.03034235111408634, 0.003900553470430168]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.29507577419281, 22.75462532043457, 1.8176594972610474]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03332027047872543, 0.03502587974071503, 0.002870909869670868]
            sat_frac: 0.0
            max_tilt_deg: 6.021259784698486
          tuned:
            chatter: [0.028405390679836273, 0.030342351645231247, 0.0039005533326417208]
            sat_frac: 0.0
            max_tilt_deg: 5.510116100311279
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
          rms_late_mm: {mean: 392.9654636303894, p50: 392.9131329059601, p95: 393.5192346572876, p99: 393.62601339817047}
          tilt_deg: {p95: 5.41740620136261, max: 5.505283355712891}
          heading_deg: {p50: 6.662796258926392, p95: 6.663967251777649}
          chatter: [0.02827923979202751, 0.03020084308445803, 0.003899372505657084]
          sat_frac: {mean: 0.0, max: 0.0}
          margin_min: [1.2951462268829346, 22.745973587036133, 1.817031979560852]
          bounds_hold: 1.0
        paired:
          flights: 512
          paper:
            chatter: [0.03294038027524948, 0.03465360403060913, 0.002866008086130023]
            sat_frac: 0.0
            max_tilt_deg: 6.009801864624023
          tuned:
            chatter: [0.028279239311814308, 0.030200842767953873, 0.003899372648447752]
            sat_frac: 0.0
            max_tilt_deg: 5.505283355712891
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
          diverged: 58
          divergence_ci95: [0.08865964270012361, 0.14366262758554352]
          rms_late_mm: {mean: 10.513634188613539, p50: 8.662705775350332, p95: 13.925025379285213, p99: 46.753078773617354}
          tilt_deg: {p95: 13.523368024826045, max: 56.08124542236328}
          heading_deg: {p50: 0.45817944407463074, p95: 58.00665397644041}
          chatter: [22.998689017106784, 24.238658087894255, 1.8070490488922017]
          sat_frac: {mean: 0.056960475468999884, max: 0.5577768683433533}
          margin_min: [-25.786956787109375, -2137.5791015625, -7.572742462158203]
          bounds_hold: 0.01762114537444934
        paired:
          flights: 378
          paper:
            chatter: [12.683481216430664, 12.734399795532227, 1.3247466087341309]
            sat_frac: 0.018183201551437378
            max_tilt_deg: 31.90269660949707
          tuned:
            chatter: [22.58683204650879, 23.875350952148438, 1.5410065650939941]
            sat_frac: 0.03266100957989693
            max_tilt_deg: 56.08124542236328
          tilted: {limit_deg: 25.0, paper: 1, tuned: 1, only_paper: 1, only_tuned: 1}
      tanh:
        paper:
          flights: 512
          diverged: 171
          divergence_ci95: [0.29450183733367963, 0.37593954132430873]
          rms_late_mm: {mean: 11.742270527041551, p50: 11.338701471686363, p95: 17.116615548729897, p99: 20.873920992016796}
          tilt_deg: {p95: 12.851602554321289, max: 29.088603973388672}
          heading_deg: {p50: 0.36967164278030396, p95: 0.7412658929824829}
          chatter: [11.80602711456612, 11.899327431955646, 1.3088388280435042]
          sat_frac: {mean: 0.015896280727668768, max: 0.18592563271522522}
          margin_min: [-5.883020401000977, -173.7308807373047, -3.549250602722168]
          bounds_hold: 0.0967741935483871
        tuned:
          flights: 512
          diverged: 74
          divergence_ci95: [0.11671916196909964, 0.17763767233388728]
          rms_late_mm: {mean: 10.814039700571023, p50: 8.714512921869755, p95: 13.555774698033927, p99: 53.63562695682048}
          tilt_deg: {p95: 13.696596860885611, max: 76.10359954833984}
          heading_deg: {p50: 0.42681674659252167, p95: 64.40203819274899}
          chatter: [23.774701641030507, 25.230524396243162, 1.8014383653527526]
          sat_frac: {mean: 0.052359877660292195, max: 0.5653738379478455}
          margin_min: [-240.9757537841797, -517694.625, -15.795146942138672]
          bounds_hold: 0.02511415525114155
        paired:
          flights: 341
          paper:
            chatter: [11.80602741241455, 11.899327278137207, 1.3088388442993164]
            sat_frac: 0.015896279364824295
            max_tilt_deg: 29.088603973388672
          tuned:
            chatter: [21.46152114868164, 22.52606964111328, 1.4723289012908936]
            sat_frac: 0.024908510968089104
            max_tilt_deg: 17.74399185180664
          tilted: {limit_deg: 25.0, paper: 1, tuned: 0, only_paper: 1, only_tuned: 0}
  gate:
    'scenario1: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario1: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 16.68 vs 16.64 deg'}
    'scenario1: chattering': {passed: true, detail: 'U2..U4 1.39x, 1.00x, 1.19x the paper''s, limit 2x'}
    'scenario1: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario2: divergence': {passed: true, detail: tuned 0 vs paper 0 of 512}
    'scenario2: tilt': {passed: true, detail: '0 flights past 25 deg vs the paper''s 0 (only tuned 0,
        only paper 0: sign test p = 1, fails at <= 0.05); largest 5.51 vs 6.02 deg'}
    'scenario2: chattering': {passed: true, detail: 'U2..U4 0.85x, 0.87x, 1.36x the paper''s, limit 2x'}
    'scenario2: bounds': {passed: true, detail: hold on 100.00 % of flights}
    'scenario3: divergence': {passed: true, detail: tuned 58 vs paper 134 of 512}
    'scenario3: tilt': {passed: true, detail: '1 flights past 25 deg vs the paper''s 1 (only tuned 1,
        only paper 1: sign test p = 0.75, fails at <= 0.05); largest 56.08 vs 31.90 deg'}
    'scenario3: chattering': {passed: true, detail: 'U2..U4 1.78x, 1.87x, 1.16x the paper''s, limit 2x'}
    'scenario3: saturation': {passed: true, detail: mean 0.0327 vs paper 0.0182 + 0.02}
  gate_passed: true
