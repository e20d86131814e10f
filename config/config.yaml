# The paper's scenes and the resolution of each stage. See workflow/schemas/ for
# every key's meaning and allowed range.
kernel:
  n_linear: 200
  n_log: 200
  min_gap: 1.0e-12
hfunc:
  n_d: 41
  d_max: 0.99
  coarse_n: [2, 3, 4, 5, 6]
bounds:
  n_d: 100
  d_max: 0.999
  n_rho: 51
  n_t: 101
plot:
  dpi: 150
