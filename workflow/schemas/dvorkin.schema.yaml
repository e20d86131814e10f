# Schema of the config section `dvorkin` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: 'touching grains and Dvorkin''s contact-cement law: the factors, film to touching, the solvers'' verification'
type: object
additionalProperties: false
required: [factors, touching, verification]
properties:
  factors:
    description: 'dvorkin stage: Dvorkin''s contact-cement law against the exact touching-grain model'
    type: object
    additionalProperties: false
    required: [grain, cements, critical_porosity, coordination, lambdas, alphas, sweep_cement_nu, pressures]
    properties:
      grain: {$ref: '#/definitions/moduli', description: grain moduli (GPa)}
      cements:
        type: object
        minProperties: 1
        additionalProperties: {$ref: '#/definitions/moduli'}
        description: cement name -> moduli (GPa)
      critical_porosity: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      coordination: {type: number, minimum: 1, maximum: 20}
      lambdas: {$ref: '#/definitions/log_axis', description: Lambda_n (Sn) and Lambda_t (St) of the map}
      alphas: {$ref: '#/definitions/alpha_axis', description: cement radii a/R of the map and scenes}
      sweep_cement_nu:
        type: number
        minimum: 0
        exclusiveMaximum: 0.5
        description: cement Poisson ratio of the map's library calls
      pressures:
        $ref: '#/definitions/positive_grid'
        description: confining pressures (MPa) of the Hertz-Mindlin check
  touching:
    description: the sweep from the film (d < 1) to touching grains
    type: object
    additionalProperties: false
    required: [alpha, d]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, maximum: 0.8, description: cement radius a/R}
      d: {$ref: '#/definitions/log_axis', description: d = a^2/(2 R h0)}
  verification:
    description: evidence for the sphere-gap solvers
    type: object
    additionalProperties: false
    required: [nu1, stiffness_ratio, d, h0_over_a, scene, h0_over_R, second_points, second, cases, levels, orders, reference,
      low_stiffness_ratio, high_stiffness_ratio, axis_lambdas]
    properties:
      nu1: {$ref: '#/definitions/poisson_ratio'}
      stiffness_ratio: {$ref: '#/definitions/positive_grid', description: M1/M2 of the eq. (7) comparison}
      d:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      h0_over_a: {type: number, exclusiveMinimum: 0, maximum: 1}
      scene: {$ref: '#/definitions/dvorkin_point'}
      h0_over_R:
        type: array
        minItems: 2
        items: {type: number, exclusiveMinimum: 0, maximum: 0.01}
      second_points: {type: array, minItems: 1, items: {$ref: '#/definitions/dvorkin_point'}}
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
      cases: {type: array, minItems: 1, items: {$ref: '#/definitions/dvorkin_case'}}
      levels: {type: array, minItems: 1, items: {type: integer, minimum: 1, maximum: 56}}
      orders: {type: array, minItems: 1, items: {type: integer, minimum: 2, maximum: 30}}
      reference: {$ref: '#/definitions/sphere_resolution'}
      low_stiffness_ratio:
        type: array
        minItems: 2
        items: {type: number, exclusiveMinimum: 0, maximum: 0.01}
      high_stiffness_ratio: {type: array, minItems: 1, items: {type: number, minimum: 10}}
      axis_lambdas:
        type: array
        minItems: 3
        items: {type: number, exclusiveMinimum: 0, maximum: 100000.0}
definitions:
  alpha_axis:
    description: 'cement radii a/R in (0, 0.8]: a list, or {lo, hi, n} log-spaced'
    oneOf:
    - type: array
      minItems: 1
      items: {type: number, exclusiveMinimum: 0, maximum: 0.8}
    - type: object
      additionalProperties: false
      required: [lo, hi, n]
      properties:
        lo: {type: number, exclusiveMinimum: 0, maximum: 0.8}
        hi: {type: number, exclusiveMinimum: 0, maximum: 0.8}
        n: {type: integer, minimum: 2}
  dvorkin_case:
    type: object
    additionalProperties: false
    required: [alpha, Lambda, h0_over_R]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, maximum: 1}
      Lambda: {$ref: '#/definitions/lambda'}
      h0_over_R: {type: number, minimum: 0, maximum: 1}
  dvorkin_point:
    type: object
    additionalProperties: false
    required: [alpha, Lambda]
    properties:
      alpha: {type: number, exclusiveMinimum: 0, maximum: 1}
      Lambda: {$ref: '#/definitions/lambda'}
  lambda:
    description: Dvorkin's Lambda_n or Lambda_t
    type: number
    minimum: 0.0001
    maximum: 10000.0
  log_axis:
    description: a list of positive values, or {lo, hi, n} for n log-spaced values from lo to hi
    oneOf:
    - {$ref: '#/definitions/positive_grid'}
    - type: object
      additionalProperties: false
      required: [lo, hi, n]
      properties:
        lo: {$ref: '#/definitions/positive'}
        hi: {$ref: '#/definitions/positive'}
        n: {type: integer, minimum: 2}
  moduli:
    description: bulk and shear modulus (GPa) of an isotropic solid with Poisson ratio in (-1, 0.5)
    type: object
    additionalProperties: false
    required: [K, G]
    properties: {K: {$ref: '#/definitions/positive'}, G: {$ref: '#/definitions/positive'}}
  sphere_resolution:
    type: object
    additionalProperties: false
    properties:
      axis_levels: {type: integer, minimum: 1, maximum: 60}
      rim_levels: {type: integer, minimum: 1, maximum: 60}
      order: {type: integer, minimum: 2, maximum: 30}
      grading: {type: number, minimum: 0.05, maximum: 0.7}
      tol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
