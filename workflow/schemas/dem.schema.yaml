# Schema of the config section `dem` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: 'stage dem: the laws in a DEM packing (YADE): packing, bridges, loading, the cemented scene'
type: object
additionalProperties: false
required: [packing, bridges, loading, cement]
properties:
  packing:
    description: 'the DEM scene''s packing: a seeded periodic cloud compressed isotropically in YADE (SI units)'
    type: object
    additionalProperties: false
    required: [n, rel_fuzz, seed, r_mean, cloud_porosity, young, density, stress, unbalanced, max_steps]
    properties:
      n: {type: integer, minimum: 8, maximum: 100000, description: number of spheres}
      rel_fuzz:
        type: number
        minimum: 0
        maximum: 0.9
        description: radii uniform in r_mean (1 +- rel_fuzz)
      seed: {type: integer, minimum: 0}
      r_mean: {type: number, exclusiveMinimum: 0, maximum: 1, description: mean radius (m)}
      cloud_porosity:
        type: number
        minimum: 0.62
        exclusiveMaximum: 1
        description: porosity of the initial cloud
      young:
        type: number
        exclusiveMinimum: 0
        maximum: 1000000000000.0
        description: Young's modulus of the compaction contacts (Pa)
      density: {type: number, exclusiveMinimum: 0, maximum: 100000.0, description: kg/m^3}
      stress:
        type: number
        exclusiveMinimum: 0
        maximum: 1000000000.0
        description: isotropic compaction stress (Pa)
      unbalanced:
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        description: unbalanced force at which compaction stops
      max_steps: {type: integer, minimum: 1, maximum: 10000000}
  bridges:
    description: the bridge rule (gaps in mean radii, binder volume in mean particle volumes) and the materials (Pa)
    type: object
    additionalProperties: false
    required: [min_gap, gap_threshold, binder_volume, d_max, E1, nu1, G2, nu2, repeats, reference]
    properties:
      min_gap:
        type: number
        exclusiveMinimum: 0
        maximum: 0.5
        description: smallest surface gap after scaling the radii
      gap_threshold:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: a bridge joins every pair closer than this
      binder_volume: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: binder per bridge}
      d_max:
        $ref: '#/definitions/shape_parameter'
        description: cap on d (a bridge holds less binder beyond it)
      E1:
        type: number
        exclusiveMinimum: 0
        maximum: 10000000000000.0
        description: particle Young's modulus (Pa)
      nu1: {$ref: '#/definitions/poisson_ratio'}
      G2:
        type: number
        exclusiveMinimum: 0
        maximum: 10000000000000.0
        description: binder shear modulus (Pa)
      nu2: {$ref: '#/definitions/poisson_ratio'}
      repeats: {$ref: '#/definitions/repeats'}
      reference: {$ref: '#/definitions/film_reference'}
  loading:
    description: every law's stiffness by the exact static solve; the reference law's uniaxial-strain loading along each axis of the periodic cell in YADE
    type: object
    additionalProperties: false
    required: [solver_tol, strain, ramp_steps, check_interval, unbalanced, max_steps, damping, dt_safety, density]
    properties:
      solver_tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3, description: "conjugate gradients' tolerance on the exact solve's relative residual"}
      strain:
        type: number
        minimum: -0.01
        maximum: 0.01
        not: {const: 0}
        description: 'imposed strain (negative: compression)'
      ramp_steps: {type: integer, minimum: 1, maximum: 1000000}
      check_interval:
        type: integer
        minimum: 1
        maximum: 100000
        description: steps between checks of the unbalanced force
      unbalanced:
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        description: unbalanced force at which a state counts as relaxed
      max_steps: {type: integer, minimum: 1, maximum: 100000000}
      damping: {type: number, minimum: 0, exclusiveMaximum: 1, description: YADE's local damping}
      dt_safety:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: time step as a fraction of the bonds' critical step
      density:
        type: number
        exclusiveMinimum: 0
        maximum: 100000.0
        description: particle density (kg/m^3)
  cement:
    description: 'the cemented-sand scene: the packing''s grains touching, cement at each contact (Dvorkin''s geometry, h0
      = 0), the materials (Pa)'
    type: object
    additionalProperties: false
    required: [contact_threshold, cement_volume, E1, nu1, G2, nu2, repeats, reference]
    properties:
      contact_threshold:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: pairs closer than this (mean radii) touch, once the closest pair touches
      cement_volume:
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        description: cement per contact (mean particle volumes)
      E1:
        type: number
        exclusiveMinimum: 0
        maximum: 10000000000000.0
        description: grain Young's modulus (Pa)
      nu1: {$ref: '#/definitions/poisson_ratio'}
      G2:
        type: number
        exclusiveMinimum: 0
        maximum: 10000000000000.0
        description: cement shear modulus (Pa)
      nu2: {$ref: '#/definitions/poisson_ratio'}
      repeats: {$ref: '#/definitions/repeats'}
      reference: {$ref: '#/definitions/cement_reference'}
definitions:
  film_reference:
    description: the film scene's reference law (layer) at every bridge by Chebyshev interpolation in ln(h0/a) and d, checked by direct solves
    type: object
    additionalProperties: false
    required: [counts, n_check, seed]
    properties:
      counts:
        type: object
        additionalProperties: false
        required: [h0_over_a, d]
        properties:
          h0_over_a: {type: integer, minimum: 2, maximum: 64, description: nodes in ln(h0/a)}
          d: {type: integer, minimum: 2, maximum: 64}
      n_check: {type: integer, minimum: 1, description: bridges also solved directly}
      seed: {type: integer, minimum: 0}
  cement_reference:
    description: the cemented scene's reference law (grain) at every bond by Chebyshev interpolation in alpha = a/R, checked by direct solves
    type: object
    additionalProperties: false
    required: [counts, n_check, seed]
    properties:
      counts:
        type: object
        additionalProperties: false
        required: [alpha]
        properties:
          alpha: {type: integer, minimum: 2, maximum: 64}
      n_check: {type: integer, minimum: 1, description: bonds also solved directly}
      seed: {type: integer, minimum: 0}
