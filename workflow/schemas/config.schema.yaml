$schema: "http://json-schema.org/draft-07/schema#"
description: >
  Configuration of the bindercontact replication workflow. Beyond what this schema
  states, two rules are checked after it (bindercontact.replication.config): every
  list of numbers must be strictly increasing, and every {lo, hi} or {min, max} pair
  needs lo < hi (min < max).
type: object
additionalProperties: false
required: [kernel, hfunc, bounds, plot, scene, adequacy, adequacy_cost, model_choice, normal, normal_convergence, normal_stability, normal_errata, normal_cost, tangential, tangential_coupling, tangential_derivation, tangential_convergence, tangential_cost, adequacy_map, adequacy_tangential, adequacy_layer, adequacy_layer_tangential, fastlaw, dvorkin, dvorkin_touching, dvorkin_verification, dem_packing, dem_bridges, dem_loading, dem_cement, envelope, layer_table, resources]
definitions:
  count:
    type: integer
    minimum: 2
  shape_parameter:
    type: number
    minimum: 0
    exclusiveMaximum: 1
  poisson_ratio:
    type: number
    exclusiveMinimum: -1
    exclusiveMaximum: 0.5
  positive:
    type: number
    exclusiveMinimum: 0
  positive_grid:
    type: array
    minItems: 1
    items: {$ref: "#/definitions/positive"}
  d_grid:
    type: array
    minItems: 1
    items: {$ref: "#/definitions/shape_parameter"}
  fem_radius:
    description: "radius L/a of the FEM's particle domain (the library allows 10 to 1e6)"
    type: number
    minimum: 10
    maximum: 1.0e+6
  fem_grading:
    type: number
    exclusiveMinimum: 0
    maximum: 0.7
  joint:
    type: object
    additionalProperties: false
    required: [h0, nu2, stiffness_ratio, d]
    properties:
      h0: {$ref: "#/definitions/positive"}
      nu2: {$ref: "#/definitions/poisson_ratio"}
      stiffness_ratio: {$ref: "#/definitions/positive"}
      d: {$ref: "#/definitions/shape_parameter"}
  job_resources:
    description: "what a cluster job of the rule asks for: runtime (minutes), memory (MB)"
    type: object
    additionalProperties: false
    required: [runtime, mem_mb]
    properties:
      runtime: {type: integer, minimum: 1}
      mem_mb: {type: integer, minimum: 100}
  repeats:
    type: integer
    minimum: 1
  ratio_axis:
    description: "E1/E2 values: a list, or {lo, hi, n} for a log-spaced grid"
    oneOf:
      - {$ref: "#/definitions/positive_grid"}
      - type: object
        additionalProperties: false
        required: [lo, hi, n]
        properties:
          lo: {$ref: "#/definitions/positive"}
          hi: {$ref: "#/definitions/positive"}
          n: {type: integer, minimum: 2}
  accurate_resolution:
    type: object
    additionalProperties: false
    properties:
      levels: {type: integer, minimum: 2, maximum: 30}
      order: {type: integer, minimum: 2, maximum: 30}
      grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      coarse: {type: integer, minimum: 0}
      rtol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  reference_resolution:
    description: "the accurate discretization errors are measured against (levels, order, coarse; no error control)"
    type: object
    additionalProperties: false
    required: [levels, order, coarse]
    properties:
      levels: {type: integer, minimum: 2, maximum: 30}
      order: {type: integer, minimum: 2, maximum: 30}
      coarse: {type: integer, minimum: 1}
  tangential_resolution:
    type: object
    additionalProperties: false
    properties:
      levels: {type: integer, minimum: 1, maximum: 60}
      order: {type: integer, minimum: 2, maximum: 40}
      grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      interior: {type: integer, minimum: 1, maximum: 50}
      modes: {type: integer, minimum: 1, maximum: 24}
      tol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  tangential_case:
    type: object
    additionalProperties: false
    required: [ratio, h0_over_a, d, nu1]
    properties:
      ratio: {$ref: "#/definitions/positive"}
      h0_over_a: {type: number, exclusiveMinimum: 0, maximum: 1}
      d: {$ref: "#/definitions/shape_parameter"}
      nu1: {type: number, minimum: 0, exclusiveMaximum: 0.5}
  paper_resolution:
    type: object
    additionalProperties: false
    required: [N, M]
    properties:
      N: {type: integer, minimum: 2}
      M: {type: integer, minimum: 1}
      pz_rule: {enum: [exact, trapezoid, literal]}
  log10_range:
    description: "[lo, hi] of a log10-uniform coordinate"
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, minimum: -100, maximum: 100}
  fastlaw_box:
    description: "a box of physical inputs (E2 = G2 = a = 1): log10 of E1/E2 (G1/G2), log10 h0/a, d, nu1, each [lo, hi]; face_fraction of the points put on a face"
    type: object
    additionalProperties: false
    required: [log10_modulus_ratio, log10_h0_over_a, d, nu1, face_fraction]
    properties:
      log10_modulus_ratio: {$ref: "#/definitions/log10_range"}
      log10_h0_over_a: {$ref: "#/definitions/log10_range"}
      d: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/shape_parameter"}}
      nu1: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/poisson_ratio"}}
      face_fraction: {type: number, minimum: 0, maximum: 1}
  fastlaw_points:
    description: "n seeded random points of a box"
    type: object
    additionalProperties: false
    required: [n, seed, box]
    properties:
      n: {type: integer, minimum: 1, maximum: 100000000}
      seed: {type: integer, minimum: 0}
      box: {$ref: "#/definitions/fastlaw_box"}
  fastlaw_sets:
    description: "validation sets by name (lower-case letters; 'corners' is reserved for the piece-edge points)"
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[a-z]+$", not: {const: corners}}
    additionalProperties: {$ref: "#/definitions/fastlaw_points"}
  node_count: {type: integer, minimum: 1, maximum: 64}
  fastlaw_table:
    description: >
      a table: piece edges in s = log10 eps (strictly increasing, one more than the
      pieces), Chebyshev nodes per piece and axis, solver resolution, validation design
      (random sets, the corners at every piece edge, reference resolution, bound factor,
      reference points per job)
    type: object
    additionalProperties: false
    required: [edges, pieces, resolution, validation]
    properties:
      edges: {type: array, minItems: 2, items: {type: number, minimum: -30, maximum: 30}}
      pieces: {type: array, minItems: 1}
      resolution: {type: object}
      validation:
        type: object
        additionalProperties: false
        required: [boxes, corners, reference, bound_factor, chunk_points]
        properties:
          boxes: {$ref: "#/definitions/fastlaw_sets"}
          corners:
            type: object
            additionalProperties: false
            required: [d, nu1]
            properties:
              d: {$ref: "#/definitions/d_grid"}
              nu1: {type: array, minItems: 1, items: {$ref: "#/definitions/poisson_ratio"}}
          reference: {type: object}
          bound_factor: {type: number, minimum: 1, maximum: 100}
          chunk_points: {type: integer, minimum: 1, maximum: 100000}
  normal_table_resolution:
    description: "resolution of bindercontact.reduced.normal.accurate_operator"
    type: object
    additionalProperties: false
    required: [levels, order, grading, coarse]
    properties:
      levels: {type: integer, minimum: 2, maximum: 30}
      order: {type: integer, minimum: 2, maximum: 30}
      grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      coarse: {type: integer, minimum: 0, maximum: 10}
  graded_tangential_resolution:
    description: "resolution of the tangential vector model, levels per point base_levels + levels_per_decade * ceil(log10(1/kappa_min)), capped"
    type: object
    additionalProperties: false
    required: [order, grading, interior, base_levels, levels_per_decade, max_levels]
    properties:
      order: {type: integer, minimum: 2, maximum: 40}
      grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      interior: {type: integer, minimum: 1, maximum: 50}
      base_levels: {type: integer, minimum: 1, maximum: 60}
      levels_per_decade: {type: integer, minimum: 0, maximum: 10}
      max_levels: {type: integer, minimum: 1, maximum: 60}
  corrected_fit:
    description: "fit of a corrected form: grid of compliance fractions t = 1/(1 + exp(-u)) by d by nu1, digits kept, solver resolution"
    type: object
    additionalProperties: false
    required: [grid, digits, resolution]
    properties:
      grid:
        type: object
        additionalProperties: false
        required: [u, d, nu1]
        properties:
          u:
            type: object
            additionalProperties: false
            required: [lo, hi, n]
            properties:
              lo: {type: number, minimum: -40, maximum: 40}
              hi: {type: number, minimum: -40, maximum: 40}
              n: {type: integer, minimum: 2, maximum: 10000}
          d:
            type: object
            additionalProperties: false
            required: [lo, hi, n]
            properties:
              lo: {$ref: "#/definitions/shape_parameter"}
              hi: {$ref: "#/definitions/shape_parameter"}
              n: {type: integer, minimum: 2, maximum: 1000}
          nu1: {type: array, minItems: 1, items: {type: number, minimum: 0, exclusiveMaximum: 0.5}}
      digits: {type: integer, minimum: 1, maximum: 17}
      resolution: {type: object}
  moduli:
    description: "bulk and shear modulus (GPa) of an isotropic solid with Poisson ratio in (-1, 0.5)"
    type: object
    additionalProperties: false
    required: [K, G]
    properties:
      K: {$ref: "#/definitions/positive"}
      G: {$ref: "#/definitions/positive"}
  log_axis:
    description: "a list of positive values, or {lo, hi, n} for n log-spaced values from lo to hi"
    oneOf:
      - {$ref: "#/definitions/positive_grid"}
      - type: object
        additionalProperties: false
        required: [lo, hi, n]
        properties:
          lo: {$ref: "#/definitions/positive"}
          hi: {$ref: "#/definitions/positive"}
          n: {type: integer, minimum: 2}
  alpha_axis:
    description: "cement radii a/R in (0, 0.8]: a list, or {lo, hi, n} log-spaced"
    oneOf:
      - {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 0.8}}
      - type: object
        additionalProperties: false
        required: [lo, hi, n]
        properties:
          lo: {type: number, exclusiveMinimum: 0, maximum: 0.8}
          hi: {type: number, exclusiveMinimum: 0, maximum: 0.8}
          n: {type: integer, minimum: 2}
  lambda:
    description: "Dvorkin's Lambda_n or Lambda_t"
    type: number
    minimum: 1.0e-4
    maximum: 1.0e+4
  dvorkin_point:
    type: object
    additionalProperties: false
    required: [alpha, Lambda]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, maximum: 1}
      Lambda: {$ref: "#/definitions/lambda"}
  dvorkin_case:
    type: object
    additionalProperties: false
    required: [alpha, Lambda, h0_over_R]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, maximum: 1}
      Lambda: {$ref: "#/definitions/lambda"}
      h0_over_R: {type: number, minimum: 0, maximum: 1}
  sphere_resolution:
    type: object
    additionalProperties: false
    properties:
      axis_levels: {type: integer, minimum: 1, maximum: 60}
      rim_levels: {type: integer, minimum: 1, maximum: 60}
      order: {type: integer, minimum: 2, maximum: 30}
      grading: {type: number, minimum: 0.05, maximum: 0.7}
      tol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
properties:
  kernel:
    description: kernel stage, the k-grid of I(k) and I_a(k).
    type: object
    additionalProperties: false
    required: [n_linear, n_log, min_gap]
    properties:
      n_linear: {$ref: "#/definitions/count", description: "uniform points on [0, 0.9]"}
      n_log: {$ref: "#/definitions/count", description: "points with 1-k log-spaced from 0.1"}
      min_gap: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: "smallest 1 - k"}
  hfunc:
    description: hfunc stage, H(d).
    type: object
    additionalProperties: false
    required: [n_d, d_max, coarse_n, check_resolution]
    properties:
      n_d: {type: integer, minimum: 7, description: "Chebyshev points in d for the fit (>= 7 for 6 coefficients)"}
      d_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "largest shape parameter d (0 < d_max < 1)"}
      coarse_n:
        type: array
        minItems: 1
        items: {type: integer, minimum: 1}
        description: point counts of the coarse rules tested as the fit's origin
      check_resolution:
        description: "the finer resolution of H(d) for its error estimate (closed_form.H_integral levels, n)"
        type: object
        additionalProperties: false
        required: [levels, n]
        properties:
          levels: {type: integer, minimum: 1, maximum: 60}
          n: {type: integer, minimum: 2, maximum: 60}
  bounds:
    description: bounds stage, b1/b2 and Appendix B.
    type: object
    additionalProperties: false
    required: [n_d, d_max, n_rho, n_t, definition_points, punch_radius, eq38_d, summary_nu1]
    properties:
      n_d: {$ref: "#/definitions/count"}
      d_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "largest shape parameter d (0 < d_max < 1)"}
      n_rho: {$ref: "#/definitions/count"}
      n_t: {$ref: "#/definitions/count"}
      definition_points:
        description: "(rho/a, d) points at which (B1) is checked against the definition (27)"
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [rho, d]
          properties:
            rho: {type: number, minimum: 0, maximum: 1}
            d: {$ref: "#/definitions/shape_parameter"}
      punch_radius: {$ref: "#/definitions/positive", description: "contact radius at which the printed p2 of (22) is integrated"}
      eq38_d: {$ref: "#/definitions/d_grid", description: "shape parameters of the (38) check"}
      summary_nu1:
        description: "nu1 at which the factor 2/(2 - nu1) of (35) is reported"
        type: array
        minItems: 1
        items: {$ref: "#/definitions/poisson_ratio"}
  plot:
    description: Figure settings only (changing them redraws figures, nothing else).
    type: object
    additionalProperties: false
    required: [dpi]
    properties:
      dpi: {type: integer, minimum: 50, maximum: 600}
  scene:
    description: The paper's Fig. 4 scene.
    type: object
    additionalProperties: false
    required: [h0_over_a, nu1, d]
    properties:
      h0_over_a: {type: number, exclusiveMinimum: 0, maximum: 1, description: "binder thickness h0/a"}
      nu1: {$ref: "#/definitions/poisson_ratio", description: "particle Poisson ratio (-1 < nu1 < 0.5)"}
      d: {$ref: "#/definitions/d_grid"}
  adequacy:
    description: FEM reference against the reduced model (7).
    type: object
    additionalProperties: false
    required: [h0, nu2, stiffness_ratio, d, h0_thin, convergence_point, gradings, radii, grading, L, check_grading, convergence_L_grading]
    properties:
      h0: {$ref: "#/definitions/positive_grid", description: "h0/a of the sweep"}
      nu2:
        type: array
        minItems: 1
        items: {$ref: "#/definitions/poisson_ratio"}
      stiffness_ratio: {$ref: "#/definitions/positive_grid", description: "E1/M2 of the sweep"}
      d: {$ref: "#/definitions/d_grid"}
      h0_thin: {type: array, minItems: 2, items: {$ref: "#/definitions/positive"}}
      convergence_point: {$ref: "#/definitions/joint"}
      gradings: {type: array, minItems: 2, items: {$ref: "#/definitions/fem_grading"}}
      radii: {type: array, minItems: 2, items: {$ref: "#/definitions/fem_radius"}}
      grading: {$ref: "#/definitions/fem_grading"}
      L: {$ref: "#/definitions/fem_radius", description: "truncation radius L/a of the particle"}
      check_grading: {$ref: "#/definitions/fem_grading"}
      convergence_L_grading: {$ref: "#/definitions/fem_grading"}
  adequacy_tangential:
    description: "mode-1 FEM reference against the reduced tangential model (10)-(14) and (43)"
    type: object
    additionalProperties: false
    required: [h0, nu2, stiffness_ratio, d, grading, L]
    properties:
      h0: {$ref: "#/definitions/positive_grid", description: "h0/a of the sweep"}
      nu2:
        type: array
        minItems: 1
        items: {$ref: "#/definitions/poisson_ratio"}
      stiffness_ratio: {$ref: "#/definitions/positive_grid", description: "G1/G2 of the sweep"}
      d: {$ref: "#/definitions/d_grid"}
      grading: {$ref: "#/definitions/fem_grading"}
      L: {type: number, minimum: 10, maximum: 1.0e+6, description: "truncation radius L/a of the particle"}
  adequacy_layer:
    description: "held-out validation of the edge-aware layer model against FEM, chunked"
    type: object
    additionalProperties: false
    required: [n_points, seed, h0_range, nu2_range, log10_ratio_range, d_range, nu1_range, fem_grading, fem_L,
               modes, lens_modes, mode_study, n_chunks]
    properties:
      n_points: {type: integer, minimum: 1, description: "held-out points drawn at random over the box"}
      seed: {type: integer, minimum: 0}
      h0_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/positive"}}
      nu2_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/poisson_ratio"}}
      log10_ratio_range: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: -6, maximum: 6},
                          description: "log10 of E1/M2"}
      d_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/shape_parameter"}}
      nu1_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/poisson_ratio"}}
      fem_grading: {$ref: "#/definitions/fem_grading"}
      fem_L: {type: number, minimum: 10, maximum: 1.0e+6, description: "truncation radius L/a of the FEM"}
      modes: {type: integer, minimum: 3, maximum: 12, description: "binder modes served (estimate from modes - 2)"}
      lens_modes: {type: integer, minimum: 0, maximum: 6}
      mode_study: {type: array, minItems: 1, items: {type: integer, minimum: 0, maximum: 12}}
      n_chunks: {type: integer, minimum: 1, description: "jobs the points are split into"}
  adequacy_layer_tangential:
    description: "held-out validation of the tangential layer model against mode-1 FEM, chunked"
    type: object
    additionalProperties: false
    required: [n_points, seed, h0_range, nu2_range, log10_ratio_range, d_range, nu1_range, fem_grading, fem_L,
               modes, lens_modes, mode_study, n_chunks]
    properties:
      n_points: {type: integer, minimum: 1, description: "held-out points drawn at random over the box"}
      seed: {type: integer, minimum: 0}
      h0_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/positive"}}
      nu2_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/poisson_ratio"}}
      log10_ratio_range: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: -6, maximum: 6},
                          description: "log10 of G1/G2"}
      d_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/shape_parameter"}}
      nu1_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/poisson_ratio"}}
      fem_grading: {$ref: "#/definitions/fem_grading"}
      fem_L: {type: number, minimum: 10, maximum: 1.0e+6, description: "truncation radius L/a of the FEM"}
      modes: {type: integer, minimum: 3, maximum: 12, description: "binder modes served (estimate from modes - 2)"}
      lens_modes: {type: integer, minimum: 0, maximum: 6}
      mode_study: {type: array, minItems: 1, items: {type: integer, minimum: 0, maximum: 12}}
      n_chunks: {type: integer, minimum: 1, description: "jobs the points are split into"}
  adequacy_cost:
    description: Timing of each model at one joint (median of repeats).
    type: object
    additionalProperties: false
    required: [point, grading, target_grading, L, repeats_closed, repeats_reduced, repeats_fem]
    properties:
      point: {$ref: "#/definitions/joint"}
      grading: {$ref: "#/definitions/fem_grading"}
      target_grading: {$ref: "#/definitions/fem_grading"}
      L: {$ref: "#/definitions/fem_radius", description: "truncation radius L/a of the particle"}
      repeats_closed: {$ref: "#/definitions/repeats"}
      repeats_reduced: {$ref: "#/definitions/repeats"}
      repeats_fem: {$ref: "#/definitions/repeats"}
  model_choice:
    description: "the contact law that chooses its model: tolerances and the map's grid"
    type: object
    additionalProperties: false
    required: [tolerances, nu2, h0_range, n_h0, log10_ratio_range, n_ratio, d, nu1]
    properties:
      tolerances:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      nu2: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 0.45}}
      h0_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/definitions/positive"}}
      n_h0: {$ref: "#/definitions/count"}
      log10_ratio_range: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
      n_ratio: {$ref: "#/definitions/count"}
      d: {$ref: "#/definitions/shape_parameter"}
      nu1: {$ref: "#/definitions/poisson_ratio"}
  envelope:
    description: "modelling-error envelope of the reduced models: nodes, grids maximized over, margin, validation"
    type: object
    additionalProperties: false
    required: [h0, nu2, log10_ratio, d, nu1, margin, n_points, seed]
    properties:
      h0: {type: array, minItems: 2, items: {$ref: "#/definitions/positive"}}
      nu2: {type: array, minItems: 2, items: {type: number, minimum: 0, maximum: 0.45}}
      log10_ratio: {type: array, minItems: 2, items: {type: number}}
      d: {type: array, minItems: 1, items: {$ref: "#/definitions/shape_parameter"}}
      nu1: {type: array, minItems: 1, items: {$ref: "#/definitions/poisson_ratio"}}
      margin: {type: number, minimum: 0}
      n_points: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
  layer_table:
    description: "the layer model's table (bindercontact.fastlaw.layer_interpolated): nodes, chunks, bound, validation"
    type: object
    additionalProperties: false
    required: [counts, n_chunks, calibration_points, calibration_seed, factor, layer_margin, n_points, seed, timed_contacts, timed_repeats]
    properties:
      counts:
        type: object
        additionalProperties: false
        required: [normal, tangential]
        properties:
          normal: {type: object, additionalProperties: false, required: [h0_over_a, nu2, log10_ratio, d, nu1], properties: {h0_over_a: {type: integer, minimum: 2}, nu2: {type: integer, minimum: 2}, log10_ratio: {type: integer, minimum: 2}, d: {type: integer, minimum: 2}, nu1: {type: integer, minimum: 2}}}
          tangential: {type: object, additionalProperties: false, required: [h0_over_a, nu2, log10_ratio, d, nu1], properties: {h0_over_a: {type: integer, minimum: 2}, nu2: {type: integer, minimum: 2}, log10_ratio: {type: integer, minimum: 2}, d: {type: integer, minimum: 2}, nu1: {type: integer, minimum: 2}}}
      n_chunks: {type: integer, minimum: 1}
      calibration_points: {type: integer, minimum: 1}
      calibration_seed: {type: integer, minimum: 0}
      factor: {type: number, minimum: 1}
      layer_margin: {type: number, minimum: 0}
      n_points: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
      timed_contacts: {type: integer, minimum: 1, description: "contacts of each timed call of the tabulated law"}
      timed_repeats: {type: integer, minimum: 1, description: "timed calls (median taken)"}
  normal:
    description: "normal stage: sweep of the Fig. 4 scene."
    type: object
    additionalProperties: false
    required: [ratios, methods_resolution, extreme_ratios]
    properties:
      ratios: {$ref: "#/definitions/ratio_axis"}
      methods_resolution:
        type: object
        additionalProperties: false
        required: [accurate]
        properties:
          accurate: {$ref: "#/definitions/accurate_resolution"}
          paper: {$ref: "#/definitions/paper_resolution"}
          paper-exact-kernel: {$ref: "#/definitions/paper_resolution"}
      extreme_ratios: {$ref: "#/definitions/positive_grid"}
  normal_convergence:
    type: object
    additionalProperties: false
    required: [ratios, d, N_values, M_values, pz_M, accurate_steps, reference]
    properties:
      ratios: {$ref: "#/definitions/positive_grid"}
      d: {$ref: "#/definitions/shape_parameter"}
      N_values: {type: array, minItems: 2, items: {type: integer, minimum: 2}}
      M_values: {type: array, minItems: 1, items: {type: integer, minimum: 1}}
      pz_M: {type: integer, minimum: 1, description: "Gauss points 2 pz_M per interval in the P_z-rule study"}
      accurate_steps: {type: array, minItems: 2, items: {type: integer, minimum: 2, maximum: 24}}
      reference: {$ref: "#/definitions/reference_resolution"}
  normal_stability:
    type: object
    additionalProperties: false
    required: [ratios, h0_values, d_values, paper_N, paper_M, gauss_N, gauss_M, coarse_resolution, reference]
    properties:
      ratios: {$ref: "#/definitions/ratio_axis"}
      h0_values: {$ref: "#/definitions/positive_grid"}
      d_values: {$ref: "#/definitions/d_grid"}
      paper_N: {type: integer, minimum: 2}
      paper_M: {type: integer, minimum: 1}
      gauss_N: {type: array, minItems: 1, items: {type: integer, minimum: 2}}
      gauss_M: {type: array, minItems: 1, items: {type: integer, minimum: 1}}
      coarse_resolution: {$ref: "#/definitions/accurate_resolution"}
      reference: {$ref: "#/definitions/reference_resolution"}
  normal_errata:
    description: "the printed forms of Appendix A against the intended scheme, at one point of the Fig. 4 scene"
    type: object
    additionalProperties: false
    required: [ratio, d, N, M, a, pz_N]
    properties:
      ratio: {$ref: "#/definitions/positive", description: "E1/E2"}
      d: {$ref: "#/definitions/shape_parameter"}
      N: {type: integer, minimum: 2, description: "uniform intervals of the scheme"}
      M: {type: integer, minimum: 1, description: "2M Gauss points per interval"}
      a: {$ref: "#/definitions/positive", description: "contact radius (units of the scene's a) at which Delta = 1/(2N) is tried"}
      pz_N: {type: array, minItems: 1, items: {type: integer, minimum: 2}, description: "N of the (A12) end-weight study"}
  normal_cost:
    type: object
    additionalProperties: false
    required: [ratio, d, repeats, cold_repeats, accurate_steps, paper_N, paper_M, generic_steps, targets, reference, sweep_repeats]
    properties:
      ratio: {$ref: "#/definitions/positive"}
      d: {$ref: "#/definitions/shape_parameter"}
      repeats: {$ref: "#/definitions/repeats"}
      cold_repeats: {$ref: "#/definitions/repeats"}
      accurate_steps: {type: array, minItems: 1, items: {type: integer, minimum: 2, maximum: 24}}
      paper_N: {type: array, minItems: 1, items: {type: integer, minimum: 2}}
      paper_M: {type: integer, minimum: 1}
      generic_steps: {type: array, minItems: 1, items: {type: integer, minimum: 2, maximum: 12}}
      targets: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}}
      reference: {$ref: "#/definitions/reference_resolution"}
      sweep_repeats: {$ref: "#/definitions/repeats"}
  tangential:
    type: object
    additionalProperties: false
    required: [ratios, extreme_ratios, resolution]
    properties:
      ratios: {$ref: "#/definitions/ratio_axis"}
      extreme_ratios: {$ref: "#/definitions/positive_grid"}
      resolution: {$ref: "#/definitions/tangential_resolution"}
  tangential_coupling:
    type: object
    additionalProperties: false
    required: [nu_values, ratios, d_values, fit_max_nu, resolution]
    properties:
      nu_values: {type: array, minItems: 3, items: {type: number, minimum: 0, exclusiveMaximum: 0.5}}
      ratios: {$ref: "#/definitions/positive_grid"}
      d_values: {$ref: "#/definitions/d_grid"}
      fit_max_nu: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5}
      resolution: {$ref: "#/definitions/tangential_resolution"}
  tangential_derivation:
    type: object
    additionalProperties: false
    required: [ratio, d_values, rho_points, phi_points, nu_points, resolution, hemisphere_radii, mindlin_r, n_angle]
    properties:
      ratio: {$ref: "#/definitions/positive"}
      d_values: {$ref: "#/definitions/d_grid"}
      rho_points: {type: array, minItems: 1, items: {type: number, minimum: 0, exclusiveMaximum: 1}}
      phi_points: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 6.283185307179586}}
      nu_points: {type: array, minItems: 1, items: {type: number, minimum: 0, exclusiveMaximum: 0.5}}
      resolution: {$ref: "#/definitions/tangential_resolution"}
      hemisphere_radii: {type: array, minItems: 1, items: {$ref: "#/definitions/positive"}, description: "radii of the hemispheres about Cerruti's point force"}
      mindlin_r: {type: array, minItems: 1, items: {type: number, minimum: 0, exclusiveMaximum: 1}, description: "r/a at which Mindlin's traction is checked"}
      n_angle: {type: integer, minimum: 16, description: "points of the trapezoidal rule of f_x"}
  tangential_convergence:
    type: object
    additionalProperties: false
    required: [cases, levels, orders, fixed_order, fixed_levels, modes, mesh_modes, modes_reference, reference]
    properties:
      cases: {type: array, minItems: 1, items: {$ref: "#/definitions/tangential_case"}}
      levels: {type: array, minItems: 2, items: {type: integer, minimum: 1, maximum: 60}}
      orders: {type: array, minItems: 2, items: {type: integer, minimum: 2, maximum: 40}}
      fixed_order: {type: integer, minimum: 2, maximum: 40}
      fixed_levels: {type: integer, minimum: 1, maximum: 60}
      modes: {type: array, minItems: 2, items: {type: integer, minimum: 1, maximum: 24}}
      mesh_modes: {type: integer, minimum: 1, maximum: 24}
      modes_reference: {type: integer, minimum: 2, maximum: 24, description: "modes of the reference of the modes study (above every value of modes)"}
      reference: {$ref: "#/definitions/tangential_resolution"}
  tangential_cost:
    type: object
    additionalProperties: false
    required: [case, resolutions, repeats, point_ratios, reference]
    properties:
      case: {$ref: "#/definitions/tangential_case"}
      resolutions:
        type: array
        minItems: 1
        items: {type: array, minItems: 2, maxItems: 2, items: {type: integer, minimum: 1, maximum: 60}}
      repeats: {$ref: "#/definitions/repeats"}
      point_ratios: {$ref: "#/definitions/positive_grid"}
      reference: {$ref: "#/definitions/tangential_resolution"}
  adequacy_map:
    description: The larger FEM map (target adequacy_map).
    type: object
    additionalProperties: false
    required: [h0, nu2, stiffness_ratio, d, grading, L]
    properties:
      h0: {$ref: "#/definitions/positive_grid"}
      nu2:
        type: array
        minItems: 1
        items: {$ref: "#/definitions/poisson_ratio"}
      stiffness_ratio: {$ref: "#/definitions/positive_grid"}
      d: {$ref: "#/definitions/d_grid"}
      grading: {$ref: "#/definitions/fem_grading"}
      L: {$ref: "#/definitions/fem_radius"}
  fastlaw:
    description: >
      The fast laws. tables and corrected: the settings of the package data (target
      fastlaw_tables rebuilds them); slice: the pieces and refits the default run
      rebuilds and compares with the package data; validation: held-out points of the
      default run; cost: the DEM-scale benchmark.
    type: object
    additionalProperties: false
    required: [tables, corrected, slice, validation, cost]
    properties:
      tables:
        type: object
        additionalProperties: false
        required: [normal, tangential]
        properties:
          normal:
            allOf:
              - {$ref: "#/definitions/fastlaw_table"}
              - properties:
                  pieces:
                    items:
                      type: object
                      additionalProperties: false
                      required: [n_s, n_d]
                      properties: {n_s: {$ref: "#/definitions/node_count"}, n_d: {$ref: "#/definitions/node_count"}}
                  resolution: {$ref: "#/definitions/normal_table_resolution"}
                  validation: {properties: {reference: {$ref: "#/definitions/accurate_resolution"}}}
          tangential:
            allOf:
              - {$ref: "#/definitions/fastlaw_table"}
              - properties:
                  pieces:
                    items:
                      type: object
                      additionalProperties: false
                      required: [n_s, n_d, n_gamma]
                      properties:
                        n_s: {$ref: "#/definitions/node_count"}
                        n_d: {$ref: "#/definitions/node_count"}
                        n_gamma: {$ref: "#/definitions/node_count"}
                  resolution: {$ref: "#/definitions/graded_tangential_resolution"}
                  validation: {properties: {reference: {$ref: "#/definitions/graded_tangential_resolution"}}}
      corrected:
        type: object
        additionalProperties: false
        required: [normal, tangential, bound_factor, scan]
        properties:
          normal:
            allOf:
              - {$ref: "#/definitions/corrected_fit"}
              - properties: {resolution: {$ref: "#/definitions/normal_table_resolution"}}
          tangential:
            allOf:
              - {$ref: "#/definitions/corrected_fit"}
              - properties: {resolution: {$ref: "#/definitions/graded_tangential_resolution"}}
          bound_factor: {type: number, minimum: 1, maximum: 100}
          scan: {$ref: "#/definitions/fastlaw_points"}
      slice:
        type: object
        additionalProperties: false
        required: [normal, tangential, refit]
        properties:
          normal: {type: array, items: {type: integer, minimum: 0}}
          tangential: {type: array, items: {type: integer, minimum: 0}}
          refit: {type: array, uniqueItems: true, items: {enum: [normal, tangential]}}
      validation:
        type: object
        additionalProperties: false
        required: [normal, tangential]
        properties:
          normal:
            type: object
            additionalProperties: false
            required: [boxes, reference]
            properties:
              boxes: {$ref: "#/definitions/fastlaw_sets"}
              reference: {$ref: "#/definitions/accurate_resolution"}
          tangential:
            type: object
            additionalProperties: false
            required: [boxes, reference]
            properties:
              boxes: {$ref: "#/definitions/fastlaw_sets"}
              reference: {$ref: "#/definitions/graded_tangential_resolution"}
      cost:
        type: object
        additionalProperties: false
        required: [contacts, seed, box, repeats, solver_points, reference]
        properties:
          contacts: {type: integer, minimum: 1, maximum: 10000000}
          seed: {type: integer, minimum: 0}
          box: {$ref: "#/definitions/fastlaw_box"}
          repeats: {$ref: "#/definitions/repeats"}
          solver_points:
            type: object
            additionalProperties: false
            required: [normal, tangential]
            properties:
              normal: {type: integer, minimum: 1, maximum: 10000}
              tangential: {type: integer, minimum: 1, maximum: 10000}
          reference:
            type: object
            additionalProperties: false
            required: [normal, tangential]
            properties:
              normal: {$ref: "#/definitions/accurate_resolution"}
              tangential: {$ref: "#/definitions/graded_tangential_resolution"}
  dvorkin:
    description: "dvorkin stage: Dvorkin's contact-cement law against the exact touching-grain model"
    type: object
    additionalProperties: false
    required: [grain, cements, critical_porosity, coordination, lambdas, alphas, sweep_cement_nu, pressures]
    properties:
      grain: {$ref: "#/definitions/moduli", description: "grain moduli (GPa)"}
      cements:
        type: object
        minProperties: 1
        additionalProperties: {$ref: "#/definitions/moduli"}
        description: "cement name -> moduli (GPa)"
      critical_porosity: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      coordination: {type: number, minimum: 1, maximum: 20}
      lambdas: {$ref: "#/definitions/log_axis", description: "Lambda_n (Sn) and Lambda_t (St) of the map"}
      alphas: {$ref: "#/definitions/alpha_axis", description: "cement radii a/R of the map and scenes"}
      sweep_cement_nu: {type: number, minimum: 0, exclusiveMaximum: 0.5, description: "cement Poisson ratio of the map's library calls"}
      pressures: {$ref: "#/definitions/positive_grid", description: "confining pressures (MPa) of the Hertz-Mindlin check"}
  dvorkin_touching:
    description: "the sweep from the film (d < 1) to touching grains"
    type: object
    additionalProperties: false
    required: [alpha, d]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, maximum: 0.8, description: "cement radius a/R"}
      d: {$ref: "#/definitions/log_axis", description: "d = a^2/(2 R h0)"}
  dvorkin_verification:
    description: "evidence for the sphere-gap solvers"
    type: object
    additionalProperties: false
    required: [nu1, ratios, d_values, h0_over_a, scene, h0_over_R, second_points, second, cases, levels, orders, reference, soft_ratios, stiff_ratios, axis_lambdas]
    properties:
      nu1: {$ref: "#/definitions/poisson_ratio"}
      ratios: {$ref: "#/definitions/positive_grid", description: "M1/M2 of the eq. (7) comparison"}
      d_values: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}}
      h0_over_a: {type: number, exclusiveMinimum: 0, maximum: 1}
      scene: {$ref: "#/definitions/dvorkin_point"}
      h0_over_R: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2}}
      second_points: {type: array, minItems: 1, items: {$ref: "#/definitions/dvorkin_point"}}
      second:
        type: object
        additionalProperties: false
        required: [normal_levels, normal_order, tangential_levels, tangential_order, tangential_interior]
        properties:
          normal_levels: {type: integer, minimum: 2, maximum: 16}
          normal_order: {type: integer, minimum: 2, maximum: 16}
          tangential_levels: {type: integer, minimum: 1, maximum: 60}
          tangential_order: {type: integer, minimum: 2, maximum: 40}
          tangential_interior: {type: integer, minimum: 1, maximum: 50}
      cases: {type: array, minItems: 1, items: {$ref: "#/definitions/dvorkin_case"}}
      levels: {type: array, minItems: 1, items: {type: integer, minimum: 1, maximum: 56}}
      orders: {type: array, minItems: 1, items: {type: integer, minimum: 2, maximum: 30}}
      reference: {$ref: "#/definitions/sphere_resolution"}
      soft_ratios: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2}}
      stiff_ratios: {type: array, minItems: 1, items: {type: number, minimum: 10}}
      axis_lambdas: {type: array, minItems: 3, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5}}
  dem_packing:
    description: "the DEM scene's packing: a seeded periodic cloud compressed isotropically in YADE (SI units)"
    type: object
    additionalProperties: false
    required: [n, rel_fuzz, seed, r_mean, cloud_porosity, young, density, stress, unbalanced, max_steps]
    properties:
      n: {type: integer, minimum: 8, maximum: 100000, description: "number of spheres"}
      rel_fuzz: {type: number, minimum: 0, maximum: 0.9, description: "radii uniform in r_mean (1 +- rel_fuzz)"}
      seed: {type: integer, minimum: 0}
      r_mean: {type: number, exclusiveMinimum: 0, maximum: 1, description: "mean radius (m)"}
      cloud_porosity: {type: number, minimum: 0.62, exclusiveMaximum: 1, description: "porosity of the initial cloud"}
      young: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: "Young's modulus of the compaction contacts (Pa)"}
      density: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: "kg/m^3"}
      stress: {type: number, exclusiveMinimum: 0, maximum: 1.0e+9, description: "isotropic compaction stress (Pa)"}
      unbalanced: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "unbalanced force at which compaction stops"}
      max_steps: {type: integer, minimum: 1, maximum: 10000000}
  dem_bridges:
    description: "the bridge rule (gaps in mean radii, binder volume in mean particle volumes) and the materials (Pa)"
    type: object
    additionalProperties: false
    required: [min_gap, gap_threshold, binder_volume, d_max, E1, nu1, G2, nu2, repeats]
    properties:
      min_gap: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "smallest surface gap after scaling the radii"}
      gap_threshold: {type: number, exclusiveMinimum: 0, maximum: 1, description: "a bridge joins every pair closer than this"}
      binder_volume: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "binder per bridge"}
      d_max: {$ref: "#/definitions/shape_parameter", description: "cap on d (a bridge holds less binder beyond it)"}
      E1: {type: number, exclusiveMinimum: 0, maximum: 1.0e+13, description: "particle Young's modulus (Pa)"}
      nu1: {$ref: "#/definitions/poisson_ratio"}
      G2: {type: number, exclusiveMinimum: 0, maximum: 1.0e+13, description: "binder shear modulus (Pa)"}
      nu2: {$ref: "#/definitions/poisson_ratio"}
      repeats: {$ref: "#/definitions/repeats"}
  dem_loading:
    description: "uniaxial-strain loading along each axis of the periodic cell in YADE, one run per law"
    type: object
    additionalProperties: false
    required: [strain, ramp_steps, check_interval, unbalanced, max_steps, damping, dt_safety, density]
    properties:
      strain: {type: number, minimum: -0.01, maximum: 0.01, not: {const: 0}, description: "imposed strain (negative: compression)"}
      ramp_steps: {type: integer, minimum: 1, maximum: 1000000}
      check_interval: {type: integer, minimum: 1, maximum: 100000, description: "steps between checks of the unbalanced force"}
      unbalanced: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "unbalanced force at which a state counts as relaxed"}
      max_steps: {type: integer, minimum: 1, maximum: 100000000}
      damping: {type: number, minimum: 0, exclusiveMaximum: 1, description: "YADE's local damping"}
      dt_safety: {type: number, exclusiveMinimum: 0, maximum: 1, description: "time step as a fraction of the bonds' critical step"}
      density: {type: number, exclusiveMinimum: 0, maximum: 1.0e+5, description: "particle density (kg/m^3)"}
  dem_cement:
    description: "the cemented-sand scene: the packing's grains touching, cement at each contact (Dvorkin's geometry, h0 = 0), the materials (Pa)"
    type: object
    additionalProperties: false
    required: [contact_threshold, cement_volume, E1, nu1, G2, nu2, repeats]
    properties:
      contact_threshold: {type: number, exclusiveMinimum: 0, maximum: 1, description: "pairs closer than this (mean radii) touch, once the closest pair touches"}
      cement_volume: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "cement per contact (mean particle volumes)"}
      E1: {type: number, exclusiveMinimum: 0, maximum: 1.0e+13, description: "grain Young's modulus (Pa)"}
      nu1: {$ref: "#/definitions/poisson_ratio"}
      G2: {type: number, exclusiveMinimum: 0, maximum: 1.0e+13, description: "cement shear modulus (Pa)"}
      nu2: {$ref: "#/definitions/poisson_ratio"}
      repeats: {$ref: "#/definitions/repeats"}
  resources:
    description: "cluster resources of the heavy rules (the SLURM profile reads them)"
    type: object
    additionalProperties: false
    required: [normal_sweep_chunk, normal_convergence, normal_stability, normal_cost, tangential_sweep_chunk, tangential_coupling, tangential_convergence, tangential_cost, adequacy_dataset, adequacy_cost, adequacy_map_chunk, adequacy_tangential, adequacy_layer_chunk, adequacy_layer_tangential_chunk, fastlaw_piece, fastlaw_reference, fastlaw_samples, fastlaw_corrected, fastlaw_validation, fastlaw_cost, dem_packing, dem_bridges, dem_loading, dem_cement_bridges, dem_cement_loading, envelope, model_choice, layer_table_chunk, layer_table]
    properties:
      normal_sweep_chunk: {$ref: "#/definitions/job_resources"}
      envelope: {$ref: "#/definitions/job_resources"}
      model_choice: {$ref: "#/definitions/job_resources"}
      layer_table_chunk: {$ref: "#/definitions/job_resources"}
      layer_table: {$ref: "#/definitions/job_resources"}
      normal_convergence: {$ref: "#/definitions/job_resources"}
      normal_stability: {$ref: "#/definitions/job_resources"}
      normal_cost: {$ref: "#/definitions/job_resources"}
      tangential_sweep_chunk: {$ref: "#/definitions/job_resources"}
      tangential_coupling: {$ref: "#/definitions/job_resources"}
      tangential_convergence: {$ref: "#/definitions/job_resources"}
      tangential_cost: {$ref: "#/definitions/job_resources"}
      adequacy_dataset: {$ref: "#/definitions/job_resources"}
      adequacy_cost: {$ref: "#/definitions/job_resources"}
      adequacy_map_chunk: {$ref: "#/definitions/job_resources"}
      adequacy_tangential: {$ref: "#/definitions/job_resources"}
      adequacy_layer_chunk: {$ref: "#/definitions/job_resources"}
      adequacy_layer_tangential_chunk: {$ref: "#/definitions/job_resources"}
      fastlaw_piece: {$ref: "#/definitions/job_resources"}
      fastlaw_reference: {$ref: "#/definitions/job_resources"}
      fastlaw_samples: {$ref: "#/definitions/job_resources"}
      fastlaw_corrected: {$ref: "#/definitions/job_resources"}
      fastlaw_validation: {$ref: "#/definitions/job_resources"}
      fastlaw_cost: {$ref: "#/definitions/job_resources"}
      dem_packing: {$ref: "#/definitions/job_resources"}
      dem_bridges: {$ref: "#/definitions/job_resources"}
      dem_loading: {$ref: "#/definitions/job_resources"}
      dem_cement_bridges: {$ref: "#/definitions/job_resources"}
      dem_cement_loading: {$ref: "#/definitions/job_resources"}
