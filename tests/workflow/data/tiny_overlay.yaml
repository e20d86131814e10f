# The tiny test config: what it changes in config/config.yaml, laid over it by the tests
# (tests/workflow/pipeline.py: tiny_config). Mappings merge key by key, any other value
# (lists included) replaces the main config's, and a null removes the key: the tiny run
# keeps fewer validation boxes and one cement. Sizes are chosen so that the whole
# workflow runs in a few minutes on 2 cores; every stage and claim still runs.
kernel: {n_linear: 20, n_log: 20, min_gap: 1.0e-10}
hfunc:
  n_d: 9
  d_max: 0.9
  coarse_n: [2, 3]
bounds:
  n_d: 8
  d_max: 0.9
  n_rho: 9
  n_t: 11
  definition_points:
  - {rho: 0.3, d: 0.25}
  - {rho: 1.0, d: 0.5}
  eq38_d: [0.0, 0.9]
  summary_nu1: [0.2]
plot: {dpi: 60}
scene:
  d: [0.0, 0.5]
normal:
  sweep:
    stiffness_ratio: [0.1, 1.0, 10.0]
    methods_resolution:
      paper: {N: 10, M: 2}
      paper-exact-kernel: {N: 10, M: 2}
    extreme_stiffness_ratio: [1.0e-08, 100000000.0]
  convergence:
    stiffness_ratio: [1.0]
    N_values: [10, 20, 40]
    M_values: [1, 4]
    accurate_steps: [3, 5, 7]
  stability:
    stiffness_ratio: [1.0e-06, 1.0, 1000000.0]
    h0_over_a: [0.01]
    d: [0.0, 0.999]
    paper_N: 10
    paper_M: 2
    gauss_N: [10, 40]
    gauss_M: [1, 2]
  errata:
    N: 10
    M: 2
    pz_N: [10, 20]
  cost:
    repeats: 1
    cold_repeats: 1
    accurate_steps: [3, 6]
    paper_N: [10]
    generic_steps: [3]
    targets: [1.0e-06, 0.0001]
    sweep_repeats: 1
tangential:
  sweep:
    stiffness_ratio: [0.01, 1.0, 100.0]
    extreme_stiffness_ratio: [1.0e-05, 100000.0]
  coupling:
    nu1: [0.0, 0.02, 0.05, 0.3]
    stiffness_ratio: [1.0]
    d: [0.5]
    fit_max_nu: 0.05
  derivation:
    d: [0.5]
    rho_points: [0.3, 0.9]
    phi_points: [0.0, 1.5707963267948966]
    nu_points: [0.0, 0.3]
    mindlin_r: [0.0, 0.5, 0.999]
  convergence:
    cases:
    - {stiffness_ratio: 1.0, h0_over_a: 0.25, d: 0.5, nu1: 0.2}
    levels: [4, 8]
    orders: [5, 8]
    fixed_order: 8
    fixed_levels: 10
    modes: [1, 2]
    mesh_modes: 2
    modes_reference: 4
    reference: {levels: 12, order: 10}
  cost:
    resolutions:
    - [4, 6]
    - [6, 8]
    repeats: 1
    point_stiffness_ratio: [1.0]
    reference: {levels: 12, order: 10}
adequacy:
  normal:
    h0_over_a: [0.05, 0.2]
    nu2: [0.0, 0.4]
    stiffness_ratio: [0.1, 10.0]
    d: [0.0]
    thin_h0_over_a: [0.01, 0.02, 0.04]
    gradings: [0.35, 0.5]
    radii: [30.0, 100.0]
    grading: 0.5
    check_grading: 0.35
  tangential:
    h0_over_a: [0.02, 0.1]
    nu2: [0.3]
    stiffness_ratio: [1.0]
    d: [0.0]
    grading: 0.5
  cost: {grading: 0.5, target_grading: 0.35, repeats_closed: 5, repeats_reduced: 2, repeats_fem: 1}
  map:
    h0_over_a: [0.1]
    nu2: [0.3]
    stiffness_ratio: [1.0]
    d: [0.0]
    grading: 0.5
layer:
  validation:
    normal:
      n_points: 2
      grading: 0.5
      mode_study: [2, 4]
      n_chunks: 2
    tangential:
      n_points: 2
      grading: 0.5
      mode_study: [2, 4]
      n_chunks: 2
  table:
    counts:
      normal: {h0_over_a: 2, nu2: 2, log10_ratio: 2, d: 2, nu1: 2}
      tangential: {h0_over_a: 2, nu2: 2, log10_ratio: 2, d: 2, nu1: 2}
    n_chunks: 2
    calibration_points: 3
    n_points: 3
    timed_contacts: 1000
    timed_repeats: 2
    slice: {n_nodes: 2}
law:
  envelope:
    h0_over_a: [0.01, 0.25]
    nu2: [0.0, 0.45]
    log10_ratio: [-2.0, 2.0]
    n_points: 20
  model_choice: {n_h0_over_a: 4, n_log10_ratio: 4}
fastlaw:
  slice:
    normal: [16]
    tangential: [16]
    refit: []
  validation:
    normal:
      boxes:
        box: {n: 4}
        below: {n: 1}
        above: {n: 1}
        domain: {n: 2}
    tangential:
      boxes:
        box: {n: 1}
        above: {n: 1}
        below: null
        domain: null
      reference: {order: 8, base_levels: 8, levels_per_decade: 1, max_levels: 14}
  cost:
    contacts: 2000
    repeats: 1
    solver_points: {normal: 2, tangential: 1}
    reference:
      normal: {levels: 8, order: 8}
      tangential: {order: 8, base_levels: 8, levels_per_decade: 1, max_levels: 14}
dvorkin:
  factors:
    cements: {calcite: null}
    lambdas: {lo: 0.1, hi: 1.0, n: 3}
    alphas: {lo: 0.05, hi: 0.3, n: 3}
    pressures: [10.0]
  touching:
    d: {lo: 0.1, hi: 1000000.0, n: 5}
  verification:
    stiffness_ratio: [1.0]
    d: [0.5]
    h0_over_R: [1.0e-08, 1.0e-07]
    second_points:
    - {alpha: 0.3, Lambda: 0.3}
    second: {normal_levels: 6, normal_order: 8, tangential_levels: 12, tangential_order: 8, tangential_interior: 4}
    cases:
    - {alpha: 0.3, Lambda: 0.3, h0_over_R: 0.0}
    levels: [12, 16]
    orders: [8, 10]
    reference: {axis_levels: 18, rim_levels: 22, order: 10}
    low_stiffness_ratio: [0.0001, 0.001]
    high_stiffness_ratio: [10000.0, 1000000.0]
    axis_lambdas: [10.0, 100.0, 1000.0]
rotation:
  twisting:
    h0_over_a: [0.01, 0.25]
    d: [0.0, 0.9]
    stiffness_ratio: [0.01, 100.0]
    grading: 0.35
    convergence: {gradings: [0.25, 0.35, 0.5]}
dem:
  packing: {n: 80, max_steps: 50000}
  bridges: {gap_threshold: 0.3, binder_volume: 0.0005, repeats: 2, reference: {counts: {h0_over_a: 4, d: 3}, n_check: 4}}
  loading: {ramp_steps: 100, max_steps: 20000}
  cement: {contact_threshold: 0.3, repeats: 2, reference: {counts: {alpha: 4}, n_check: 3}}
