kernel:
  n_linear: 20
  n_log: 20
  min_gap: 1.0e-10
hfunc:
  n_d: 9
  d_max: 0.9
  coarse_n: [2, 3]
bounds:
  n_d: 8
  d_max: 0.9
  n_rho: 9
  n_t: 11
plot:
  dpi: 60
