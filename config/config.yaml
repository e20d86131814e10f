# The paper's scenes and the resolution of each stage, nested by subject. See
# workflow/schemas/ (one schema file per top-level section) for every key's meaning and
# allowed range. One vocabulary: h0_over_a (binder thickness h0/a), stiffness_ratio (the
# linear modulus ratio E1/E2, G1/G2 or E1/M2, as the stage says), log10_ratio (its log10),
# d, nu1, nu2; a key ending in _range is [low, high]; n_<axis> counts the points of an axis.
# Cluster resources (runtime, memory) are the profiles' (workflow/profiles/*/config.yaml).
kernel:
  n_linear: 200
  n_log: 200
  min_gap: 1.0e-12
hfunc:
  n_d: 41
  d_max: 0.99
  coarse_n: [2, 3, 4, 5, 6]
  check_resolution: {levels: 34, n: 24}
bounds:
  n_d: 100
  d_max: 0.999
  n_rho: 51
  n_t: 101
  # Appendix B and text checks: (B1) against the definition (27) at (rho, d) points;
  # the printed p2 of (22) integrated at contact radius punch_radius; (38) at each d of
  # eq38_d; the factor 2/(2 - nu1) of (35) at each nu1 of summary_nu1.
  definition_points:
    - {rho: 0.0, d: 0.0}
    - {rho: 0.3, d: 0.25}
    - {rho: 0.7, d: 0.5}
    - {rho: 0.95, d: 0.9}
    - {rho: 1.0, d: 0.5}
  punch_radius: 2.0
  eq38_d: [0.0, 0.3, 0.9]
  summary_nu1: [0.2, 0.45]
plot:
  dpi: 150
scene:
  # The paper's Fig. 4 scene (normal, tangential and adequacy use it).
  h0_over_a: 0.25
  nu1: 0.2
  d: [0.0, 0.25, 0.5]
normal:
  sweep:
    # Stage 4 sweep (the Fig. 4 scene above): E1/E2 log grid, each method's resolution,
    # and the extreme ratios at which the limits (17), (20), (22), (24) are measured.
    stiffness_ratio: {lo: 1.0e-3, hi: 1.0e+3, n: 61}
    methods_resolution:
      accurate: {}
      paper: {N: 160, M: 4}
      paper-exact-kernel: {N: 160, M: 4}
    extreme_stiffness_ratio: [1.0e-8, 1.0e-6, 1.0e+6, 1.0e+8]
  convergence:
    # Each method's error as its resolution grows, against the accurate discretization
    # at `reference` (no error control); the P_z rules of (A12) at M = pz_M.
    stiffness_ratio: [0.01, 1.0, 100.0]
    d: 0.25
    N_values: [5, 10, 20, 40, 80, 160, 320]
    M_values: [1, 2, 4, 8]
    pz_M: 4
    accurate_steps: [2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 14]
    reference: {levels: 20, order: 18, coarse: 2}
  stability:
    stiffness_ratio: {lo: 1.0e-6, hi: 1.0e+6, n: 25}
    h0_over_a: [0.01, 0.25, 1.0]
    d: [0.0, 0.5, 0.999]
    paper_N: 40
    paper_M: 4
    gauss_N: [10, 40, 160]
    gauss_M: [1, 2, 4, 8, 16]
    coarse_resolution: {levels: 4, order: 4}
    reference: {levels: 20, order: 18, coarse: 2}
  errata:
    # The printed forms of Appendix A against the intended scheme (kernel I_a) at one
    # point of the Fig. 4 scene; Delta = 1/(2N) tried at contact radius a; the end
    # weights of (A12) at each N of pz_N.
    stiffness_ratio: 1.0
    d: 0.25
    N: 40
    M: 4
    a: 2.0
    pz_N: [10, 40, 160]
  cost:
    # Benchmark at one scene point: medians of repeats, single-threaded (OPENBLAS_NUM_THREADS=1);
    # the time per point of a sweep over the Fig. 4 grid (normal.sweep.stiffness_ratio, scene.d), median
    # of sweep_repeats.
    stiffness_ratio: 1.0
    d: 0.25
    repeats: 5
    cold_repeats: 3
    accurate_steps: [3, 4, 5, 6, 7, 8, 10, 12]
    paper_N: [10, 20, 40, 80, 160, 320]
    paper_M: 4
    generic_steps: [3, 4, 5, 6]
    targets: [1.0e-8, 1.0e-6, 1.0e-4]
    reference: {levels: 20, order: 18, coarse: 2}
    sweep_repeats: 2
tangential:
  sweep:
    # Stage 5 sweep of the Fig. 4 scene (G1/G2 log grid), extreme ratios for the limits,
    # solver resolution (empty: the defaults, verified against a second resolution).
    stiffness_ratio: {lo: 1.0e-3, hi: 1.0e+3, n: 25}
    extreme_stiffness_ratio: [1.0e-5, 1.0e-4, 1.0e+4, 1.0e+5]
    resolution: {}
  coupling:
    nu1: [0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.45, 0.49]
    stiffness_ratio: [0.1, 1.0, 10.0]
    d: [0.0, 0.5]
    fit_max_nu: 0.1
    resolution: {}
  derivation:
    # The derivation (12)-(37) checked at G1/G2 = stiffness_ratio (solver resolution: empty for its
    # defaults); Cerruti's solution by the force balance on hemispheres of hemisphere_radii,
    # Mindlin's traction at r/a = mindlin_r; f_x of (29) by a trapezoidal rule of n_angle points.
    stiffness_ratio: 1.0
    d: [0.0, 0.5]
    rho_points: [0.0, 0.3, 0.7, 0.95]
    phi_points: [0.0, 0.7853981633974483, 1.5707963267948966]
    nu_points: [0.0, 0.2, 0.45]
    resolution: {}
    hemisphere_radii: [0.5, 2.0]
    mindlin_r: [0.0, 0.3, 0.7, 0.95, 0.999]
    n_angle: 512
  convergence:
    cases:
      - {stiffness_ratio: 1.0e-3, h0_over_a: 0.01, d: 0.9, nu1: 0.45}
      - {stiffness_ratio: 1.0, h0_over_a: 0.25, d: 0.5, nu1: 0.2}
    levels: [6, 10, 14, 18]
    orders: [6, 9, 12]
    fixed_order: 12
    fixed_levels: 20
    modes: [1, 2, 3, 4]
    mesh_modes: 3
    modes_reference: 6
    reference: {levels: 26, order: 14}
  cost:
    case: {stiffness_ratio: 1.0, h0_over_a: 0.25, d: 0.5, nu1: 0.2}
    resolutions: [[8, 8], [12, 10], [16, 10], [20, 12]]
    repeats: 3
    point_stiffness_ratio: [0.001, 0.1, 1.0, 10.0, 1000.0]
    reference: {levels: 26, order: 14}
adequacy:
  normal:
    # FEM against the reduced model: sweep axes (ascending), thin-layer study,
    # convergence point and levels, FEM resolution (mesh grading, truncation radius L/a).
    h0_over_a: [0.02, 0.1, 0.25]
    nu2: [0.0, 0.3, 0.45]
    stiffness_ratio: [0.1, 1.0, 10.0]
    d: [0.0, 0.5]
    thin_h0_over_a: [0.01, 0.02, 0.05]
    convergence_point: {h0_over_a: 0.1, nu2: 0.3, stiffness_ratio: 1.0, d: 0.25}
    gradings: [0.125, 0.18, 0.25, 0.35, 0.5]
    radii: [10.0, 30.0, 100.0, 300.0, 1000.0]
    grading: 0.35
    L: 1000.0
    check_grading: 0.18
    convergence_L_grading: 0.25
  tangential:
    # Mode-1 FEM against the reduced tangential model (10)-(14) and the closed form (43):
    # sweep axes (ascending; the stiffness ratio is G1/G2) and the FEM resolution.
    h0_over_a: [0.02, 0.1, 0.25]
    nu2: [0.0, 0.3, 0.45]
    stiffness_ratio: [0.1, 1.0, 10.0]
    d: [0.0, 0.5]
    grading: 0.18
    L: 1000.0
  cost:
    point: {h0_over_a: 0.1, nu2: 0.3, stiffness_ratio: 1.0, d: 0.25}
    grading: 0.35
    target_grading: 0.18
    L: 1000.0
    repeats_closed: 200
    repeats_reduced: 20
    repeats_fem: 3
  map:
    # The larger FEM map (target adequacy_map; not built by default; h0_over_a: one job each).
    h0_over_a: [0.01, 0.02, 0.05, 0.1, 0.25, 0.5]
    nu2: [0.0, 0.1, 0.2, 0.3, 0.4, 0.45]
    stiffness_ratio: [0.01, 0.1, 1.0, 10.0, 100.0]
    d: [0.0, 0.25, 0.5]
    grading: 0.35
    L: 1000.0
layer:
  validation:
    normal:
      # The edge-aware layer model against FEM on held-out points drawn at random over the
      # box (ranges as [low, high]; E1/M2 log-uniform), split into n_chunks jobs.
      n_points: 40
      seed: 14
      h0_over_a_range: [0.01, 0.25]
      nu2_range: [0.0, 0.45]
      log10_ratio_range: [-2.0, 2.0]
      d_range: [0.0, 0.9]
      nu1_range: [0.0, 0.4]
      grading: 0.18
      L: 1000.0
      modes: 4
      lens_modes: 1
      mode_study: [1, 2, 4, 6]
      n_chunks: 4
    tangential:
      # The same for the tangential load against mode-1 FEM (log10_ratio_range: G1/G2).
      n_points: 24
      seed: 20261214
      h0_over_a_range: [0.01, 0.25]
      nu2_range: [0.0, 0.45]
      log10_ratio_range: [-2.0, 2.0]
      d_range: [0.0, 0.9]
      nu1_range: [0.0, 0.4]
      grading: 0.18
      L: 1000.0
      modes: 4
      lens_modes: 1
      mode_study: [1, 2, 4, 6]
      n_chunks: 4
  table:
    # The layer model at closed-form cost (bindercontact.fastlaw.layer_interpolated): Chebyshev
    # nodes per axis (h0/a, nu2 axis, log10 ratio, d, nu1) per problem, node solves split
    # into n_chunks jobs, the table's bound = factor x the largest error on the
    # calibration points (rounded up), the relative margin on the tabulated layer bound,
    # the held-out validation's random points (per problem) and seed, and its benchmark:
    # contacts per timed call of the tabulated law and the number of timed calls. The
    # default build rebuilds only a seeded slice of the nodes (n_nodes per problem) and
    # compares the package table with it there; `snakemake layer_tables` rebuilds them all.
    counts:
      normal: {h0_over_a: 8, nu2: 8, log10_ratio: 15, d: 6, nu1: 5}
      tangential: {h0_over_a: 7, nu2: 5, log10_ratio: 15, d: 6, nu1: 6}
    n_chunks: 8
    calibration_points: 1000
    calibration_seed: 11
    factor: 2.0
    layer_margin: 0.25
    n_points: 1000
    seed: 2029
    timed_contacts: 100000
    timed_repeats: 5
    slice: {n_nodes: 64, seed: 7}
law:
  envelope:
    # Modelling-error envelope of the reduced models (nodes in h0/a, nu2, log10 ratio; max
    # over the grids of d and nu1), its relative margin between nodes, and the validation's
    # random points (per problem) and seed.
    h0_over_a: [0.01, 0.025, 0.05, 0.1, 0.15, 0.2, 0.25]
    nu2: [0.0, 0.15, 0.3, 0.4, 0.45]
    log10_ratio: [-2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0]
    d: [0.0, 0.45, 0.9]
    nu1: [0.0, 0.4]
    margin: 0.25
    n_points: 150
    seed: 2026
  model_choice:
    # The contact law that chooses its model: tolerances (the held-out check and the map),
    # the map's grid (n_h0_over_a log-spaced h0/a, n_log10_ratio log-spaced E1/M2 or G1/G2, per nu2).
    tolerances: [0.01, 0.05]
    nu2: [0.0, 0.3, 0.45]
    h0_over_a_range: [0.01, 0.25]
    n_h0_over_a: 16
    log10_ratio_range: [-2.0, 2.0]
    n_log10_ratio: 17
    d: 0.25
    nu1: 0.2
fastlaw:
  # The fast laws (bindercontact.fastlaw.interpolated, bindercontact.fastlaw.corrected). `tables` and
  # `corrected` are the settings the package data were built with and record (target
  # fastlaw_tables rebuilds them; `make tables` installs the result): layout of each
  # table (pieces in s = log10 eps, Chebyshev nodes per axis), solver resolution,
  # held-out validation design (seeded boxes, corners at the piece edges, reference
  # resolution, bound = bound_factor x largest error, one digit), the corrected form's
  # fit grid and its bound's scan. `slice`: what the default run rebuilds and compares
  # with the package data. `validation` and `cost`: the default run's held-out points
  # (other seeds) and the DEM-scale benchmark.
  tables:
    normal:
      edges: [-9, -8, -7, -6, -5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8]
      pieces:
        - {n_s: 10, n_d: 7}
        - {n_s: 10, n_d: 8}
        - {n_s: 11, n_d: 9}
        - {n_s: 11, n_d: 11}
        - {n_s: 12, n_d: 12}
        - {n_s: 13, n_d: 13}
        - {n_s: 14, n_d: 14}
        - {n_s: 16, n_d: 16}
        - {n_s: 18, n_d: 17}
        - {n_s: 20, n_d: 17}
        - {n_s: 18, n_d: 17}
        - {n_s: 16, n_d: 15}
        - {n_s: 14, n_d: 13}
        - {n_s: 12, n_d: 13}
        - {n_s: 12, n_d: 12}
        - {n_s: 11, n_d: 11}
        - {n_s: 10, n_d: 10}
      resolution: {levels: 14, order: 14, grading: 0.5, coarse: 1}
      validation:
        boxes:
          box: {n: 4000, seed: 11, box: &box {log10_modulus_ratio: [-6, 6], log10_h0_over_a: [-3, 1], d: [0, 0.999], nu1: [0, 0.499], face_fraction: 0.25}}
          below: {n: 500, seed: 12, box: &below {log10_modulus_ratio: [-8, -6], log10_h0_over_a: [-4, -3], d: [0, 0.999], nu1: [0, 0.499], face_fraction: 0.25}}
          above: {n: 500, seed: 13, box: &above {log10_modulus_ratio: [6, 8], log10_h0_over_a: [1, 2], d: [0, 0.999], nu1: [0, 0.499], face_fraction: 0.25}}
          domain: {n: 1000, seed: 14, box: &domain {log10_modulus_ratio: [-6, 6], log10_h0_over_a: [-3, 1], d: [0.0, 0.99999], nu1: [-0.999, 0.4999], face_fraction: 0.25}}
        corners: {d: [0.0, 0.999999], nu1: [0.0, 0.4999]}
        reference: &normal_reference {levels: 16, order: 16}
        bound_factor: 2.0
        chunk_points: 1000
    tangential:
      edges: [-9, -8, -7, -6, -5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8]
      pieces:
        - {n_s: 10, n_d: 8, n_gamma: 5}
        - {n_s: 11, n_d: 9, n_gamma: 6}
        - {n_s: 11, n_d: 10, n_gamma: 7}
        - {n_s: 12, n_d: 12, n_gamma: 7}
        - {n_s: 13, n_d: 13, n_gamma: 8}
        - {n_s: 13, n_d: 14, n_gamma: 8}
        - {n_s: 15, n_d: 15, n_gamma: 9}
        - {n_s: 17, n_d: 16, n_gamma: 9}
        - {n_s: 19, n_d: 17, n_gamma: 8}
        - {n_s: 19, n_d: 17, n_gamma: 6}
        - {n_s: 16, n_d: 16, n_gamma: 4}
        - {n_s: 14, n_d: 13, n_gamma: 4}
        - {n_s: 12, n_d: 13, n_gamma: 3}
        - {n_s: 12, n_d: 12, n_gamma: 3}
        - {n_s: 11, n_d: 11, n_gamma: 3}
        - {n_s: 10, n_d: 10, n_gamma: 2}
        - {n_s: 9, n_d: 9, n_gamma: 2}
      resolution: {order: 12, grading: 0.5, interior: 2, base_levels: 16, levels_per_decade: 2, max_levels: 36}
      validation:
        boxes:
          box: {n: 1200, seed: 11, box: *box}
          below: {n: 150, seed: 12, box: *below}
          above: {n: 150, seed: 13, box: *above}
          domain: {n: 300, seed: 14, box: *domain}
        corners: {d: [0.0, 0.999999], nu1: [0.0, 0.4999]}
        reference: &tangential_reference {order: 14, grading: 0.5, interior: 2, base_levels: 20, levels_per_decade: 2, max_levels: 48}
        bound_factor: 2.0
        chunk_points: 100
  corrected:
    normal:
      grid: {u: {lo: -21.0, hi: 21.0, n: 121}, d: {lo: 0.0, hi: 0.999, n: 11}, nu1: [0.0]}
      digits: 5
      resolution: {levels: 14, order: 14, grading: 0.5, coarse: 1}
    tangential:
      grid: {u: {lo: -21.0, hi: 21.0, n: 61}, d: {lo: 0.0, hi: 0.999, n: 6}, nu1: [0.0, 0.3, 0.499]}
      digits: 5
      resolution: {order: 12, grading: 0.5, interior: 2, base_levels: 16, levels_per_decade: 2, max_levels: 36}
    bound_factor: 1.0
    scan: {n: 1000000, seed: 15, box: *domain}
  slice:
    normal: [0, 9, 16]
    tangential: [15, 16]
    refit: [normal]
  validation:
    normal:
      boxes:
        box: {n: 240, seed: 101, box: *box}
        below: {n: 40, seed: 102, box: *below}
        above: {n: 40, seed: 103, box: *above}
        domain: {n: 80, seed: 104, box: *domain}
      reference: *normal_reference
    tangential:
      boxes:
        box: {n: 60, seed: 201, box: *box}
        below: {n: 10, seed: 202, box: *below}
        above: {n: 10, seed: 203, box: *above}
        domain: {n: 20, seed: 204, box: *domain}
      reference: *tangential_reference
  cost:
    contacts: 1000000
    seed: 301
    box: {log10_modulus_ratio: [-6, 6], log10_h0_over_a: [-3, 1], d: [0, 0.999], nu1: [0, 0.499], face_fraction: 0.0}
    repeats: 5
    solver_points: {normal: 50, tangential: 10}
    reference: {normal: *normal_reference, tangential: *tangential_reference}
dvorkin:
  factors:
    # Dvorkin's contact-cement law (rockphypy, open_petro_elastic) against the exact touching-grain
    # model: moduli in GPa, the pack's critical porosity and coordination number, the (Lambda, alpha)
    # map ({lo, hi, n}: log-spaced), the cement Poisson ratio of the map's library calls, and the
    # confining pressures (MPa) of the Hertz-Mindlin check of the pack average.
    grain: {K: 36.6, G: 45.0}
    cements:
      clay: {K: 21.0, G: 7.0}
      calcite: {K: 76.8, G: 32.0}
      quartz: {K: 36.6, G: 45.0}
    critical_porosity: 0.4
    coordination: 9.0
    lambdas: {lo: 0.01, hi: 10.0, n: 13}
    alphas: {lo: 0.02, hi: 0.6, n: 13}
    sweep_cement_nu: 0.25
    pressures: [1.0, 10.0, 30.0]
  touching:
    # From the paper's film (d < 1) to touching grains at one cement radius a/R (grain, cements: dvorkin.factors).
    alpha: 0.2
    d: {lo: 0.01, hi: 1.0e+8, n: 21}
  verification:
    # Evidence for the sphere-gap solvers; scenes in Dvorkin's variables (alpha = a/R, Lambda).
    nu1: 0.2
    stiffness_ratio: [1.0e-3, 1.0, 1.0e+3]
    d: [0.01, 0.5, 0.9]
    h0_over_a: 0.25
    scene: {alpha: 0.2, Lambda: 0.2}
    h0_over_R: [1.0e-9, 1.0e-8, 1.0e-7, 1.0e-6, 1.0e-5]
    second_points:
      - {alpha: 0.1, Lambda: 0.1}
      - {alpha: 0.3, Lambda: 0.3}
      - {alpha: 0.3, Lambda: 1.0}
    second: {normal_levels: 8, normal_order: 10, tangential_levels: 20, tangential_order: 12, tangential_interior: 8}
    cases:
      - {alpha: 0.6, Lambda: 0.01, h0_over_R: 0.0}
      - {alpha: 0.02, Lambda: 10.0, h0_over_R: 0.0}
      - {alpha: 0.3, Lambda: 0.1, h0_over_R: 4.5e-10}
    levels: [8, 12, 16]
    orders: [4, 6, 8, 10]
    reference: {axis_levels: 22, rim_levels: 26, order: 12}
    low_stiffness_ratio: [1.0e-5, 1.0e-4, 1.0e-3]
    high_stiffness_ratio: [1.0e+2, 1.0e+4, 1.0e+6]
    axis_lambdas: [1.0, 10.0, 100.0, 1000.0, 10000.0]
rotation:
  twisting:
    # The joint twisted about its axis (stiffness_ratio: G1/G2; a = G2 = 1): the torsion FEM
    # (bindercontact.fem.torsion, mesh grading and truncation radius L/a) against the closed
    # form C1t + C2t on the box h0_over_a x d x stiffness_ratio (axes ascending); the FEM's
    # limits at a stiff binder (Reissner-Sagoci) and with a rigid particle (the flat layer,
    # d = 0, is solved beside the curved one's d at each h0/a); its convergence at one joint
    # over mesh gradings (ascending). About 0.5 s per joint with its two-mesh estimate.
    h0_over_a: [0.01, 0.05, 0.25]
    d: [0.0, 0.5, 0.9]
    stiffness_ratio: [0.01, 0.1, 1.0, 10.0, 100.0]
    grading: 0.18
    L: 1000.0
    stiff_binder: {h0_over_a: 0.1, d: 0.0, stiffness_ratio: 1.0e-6}
    rigid_particle: {h0_over_a: [0.01, 0.02], d: 0.9}
    convergence: {h0_over_a: 0.1, d: 0.5, stiffness_ratio: 1.0, gradings: [0.18, 0.25, 0.35]}
dem:
  packing:
    # The DEM scene (stage dem): a seeded periodic packing (YADE), SI units. 2000 spheres
    # (about 4 900 bridges): the laws' effects on the modulus moved by at most 0.6 points
    # from 500 spheres, and the modulus's spread over the three axes halved (10 % to 5 %).
    n: 2000
    rel_fuzz: 0.3
    seed: 1
    r_mean: 1.0e-3
    cloud_porosity: 0.75
    young: 1.0e+9
    density: 2600.0
    stress: 1.0e+5
    unbalanced: 1.0e-3
    max_steps: 100000
  bridges:
    # Bridge rule (gaps and volume in units of the mean radius and mean particle volume)
    # and the materials: quartz-like grains, a cement-like binder (Pa). A gap threshold
    # of 0.15 and 2 % binder per bridge (most bridges wet out to d = d_max) keep every
    # bridge at h0/a <= 0.25, inside the box where the reference (edge-aware) law was
    # validated, with about 4.9 bridges per sphere.
    min_gap: 0.01
    gap_threshold: 0.15
    binder_volume: 2.0e-2
    d_max: 0.9
    E1: 7.0e+10
    nu1: 0.2
    G2: 4.0e+9
    nu2: 0.25
    repeats: 5
    # The reference law (layer) at every bridge: solved at Chebyshev nodes in ln(h0/a) and d
    # over the bridges' span and interpolated (20 x 8 nodes: 1e-11 of the direct solves on
    # this scene), checked by direct solves at n_check seeded bridges.
    reference: {counts: {h0_over_a: 20, d: 8}, n_check: 48, seed: 3}
  loading:
    # Every law's stiffness by the exact static solve of the bonded network (conjugate
    # gradients to solver_tol), and YADE's uniaxial-strain loading along each axis of the
    # reference law beside it. At an unbalanced force of 1e-5 YADE's stiffness diagonal is
    # within 0.04 % of the exact solve's on the 2000-sphere scene (-0.05 to -0.28 % at 1e-4).
    solver_tol: 1.0e-10
    strain: -1.0e-4
    ramp_steps: 200
    check_interval: 100
    unbalanced: 1.0e-5
    max_steps: 60000
    damping: 0.7
    dt_safety: 0.5
    density: 2600.0
  cement:
    # The cemented-sand scene (stage dem): the packing's grains touching, cement at each
    # contact. Contacts: every pair closer than contact_threshold mean radii once the
    # closest pair touches (0.15, the first scene's gap threshold, gives 4.6 contacts per
    # grain; the largest gap treated as closed is then 0.15 mean radii, the median 0.05). Cement per contact in mean particle volumes (2e-3
    # gives alpha = a/R of 0.23-0.35). Quartz grains (K = 36.6 GPa, G = 45 GPa:
    # E1 = 95.8 GPa, nu1 = 0.064) and calcite cement (K = 70.2 GPa, G = 29 GPa:
    # nu2 = 0.318), the minerals' moduli of Mavko, Mukerji & Dvorkin, The Rock Physics
    # Handbook; Pa. The loading is dem.loading's, as for the first scene.
    contact_threshold: 0.15
    cement_volume: 2.0e-3
    E1: 9.58e+10
    nu1: 0.064
    G2: 2.9e+10
    nu2: 0.318
    repeats: 5
    # The reference law (grain) at every bond: Chebyshev nodes in alpha = a/R over the
    # bonds' span (16 nodes: 4e-14 of the direct solves on this scene), n_check checked bonds.
    reference: {counts: {alpha: 16}, n_check: 24, seed: 3}
