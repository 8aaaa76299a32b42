k: [1.0, 6.0, 15.0, 20.0, 1.0, 2.0]
l: [0.0, 0.0, 0.0]
Ld: [20.0, 20.0, 20.0, 20.0, 20.0, 20.0]
a:
- [1.0, 2.0]
- [25.0, 10.0]
- [64.0, 16.0]
- [400.0, 40.0]
- [1.0, 2.0]
- [25.0, 10.0]
eps: 0.3
provenance: {date: '2026-12-13T06:44:11+00:00', version: 0.1.0, source: 'dobjax.scenarios.baseline_gains():
    Table 4 with l = 0, L_d = 20 I (ref. [32]), flown here with the paper controller (prefilters kept);
    a stand-in second gains set until tuned gains exist'}
