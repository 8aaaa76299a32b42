k: [2.0718330003171954, 7.844253963945753, 15.89346543809171, 11.567719644462615, 1.8757756931905287,
  2.62688877043794]
l: [1.3318896832822291, 24.135553872887435, 2.081750868468041]
Ld: [3.3958023196618132, 6.326091211259041, 1.8421823823042547, 3.386402689234161, 7.610668969467764,
  4.0]
a:
- [0.8286855228009318, 1.314521626930463]
- [31.70528267250669, 13.501009357277923]
- [110.45147077170401, 23.989424118167033]
- [742.3831977921768, 59.57783635150376]
- [0.9153930613218616, 1.4807952558280388]
- [34.13958235691843, 8.738353156150213]
eps: 0.3661489606199635
lead: [1.0, 1.5, 1.5, 1.0]
cross: 0.95
dlead: [0.2944812222851224, 0.15807549310212918, 0.0, 0.0, 0.13139449958708027, 0.0]
dlead_w: 20.0
dlead_clip: 0.3
dob_sat: [0.0, 1.0, 1.0, 1.0]
yaw_yield: 1.0
rho_w: 2.0
provenance:
  date: '2026-12-25T10:01:04+00:00'
  version: 0.1.0
  command: python -m experiments.blend results/target_search_margin/best.yaml results/tuning_adam/tuned_gains.yaml
    --t 0.25 --set Ld6=4 --set dlead1=0.2944812222851224 --set dlead2=0.15807549310212918 --set dlead5=0.13139449958708027
    --set lead1=1 --set lead2=1.5 --set lead3=1.5 --set lead4=1 --set cross=0.95 --chain 1.15 --set dob_sat2=1
    --set dob_sat3=1 --set dob_sat4=1 --set yaw_yield=1 --set rho_w=2 --out results/tuning/blend.yaml
  a: results/target_search_margin/best.yaml
  b: results/tuning_adam/tuned_gains.yaml
  t: 0.25
  set: {Ld6: 4.0, dlead1: 0.2944812222851224, dlead2: 0.15807549310212918, dlead5: 0.13139449958708027,
    lead1: 1.0, lead2: 1.5, lead3: 1.5, lead4: 1.0, cross: 0.95, dob_sat2: 1.0, dob_sat3: 1.0, dob_sat4: 1.0,
    yaw_yield: 1.0, rho_w: 2.0}
  chain: 1.15
