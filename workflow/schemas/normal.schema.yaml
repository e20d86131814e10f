# Schema of the config section `normal` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: 'stage normal: the normal compliance of eq. (7) (sweep, convergence, stability, errata, cost)'
type: object
additionalProperties: false
required: [sweep, convergence, stability, errata, cost]
properties:
  sweep:
    description: 'normal stage: sweep of the Fig. 4 scene.'
    type: object
    additionalProperties: false
    required: [stiffness_ratio, methods_resolution, extreme_stiffness_ratio]
    properties:
      stiffness_ratio: {$ref: '#/definitions/ratio_axis'}
      methods_resolution:
        type: object
        additionalProperties: false
        required: [accurate]
        properties:
          accurate: {$ref: '#/definitions/accurate_resolution'}
          paper: {$ref: '#/definitions/paper_resolution'}
          paper-exact-kernel: {$ref: '#/definitions/paper_resolution'}
      extreme_stiffness_ratio: {$ref: '#/definitions/positive_grid'}
  convergence:
    type: object
    additionalProperties: false
    required: [stiffness_ratio, d, N_values, M_values, pz_M, accurate_steps, reference]
    properties:
      stiffness_ratio: {$ref: '#/definitions/positive_grid'}
      d: {$ref: '#/definitions/shape_parameter'}
      N_values: {type: array, minItems: 2, items: {type: integer, minimum: 2}}
      M_values: {type: array, minItems: 1, items: {type: integer, minimum: 1}}
      pz_M:
        type: integer
        minimum: 1
        description: Gauss points 2 pz_M per interval in the P_z-rule study
      accurate_steps: {type: array, minItems: 2, items: {type: integer, minimum: 2, maximum: 24}}
      reference: {$ref: '#/definitions/reference_resolution'}
  stability:
    type: object
    additionalProperties: false
    required: [stiffness_ratio, h0_over_a, d, paper_N, paper_M, gauss_N, gauss_M, coarse_resolution, reference]
    properties:
      stiffness_ratio: {$ref: '#/definitions/ratio_axis'}
      h0_over_a: {$ref: '#/definitions/positive_grid'}
      d: {$ref: '#/definitions/d_grid'}
      paper_N: {type: integer, minimum: 2}
      paper_M: {type: integer, minimum: 1}
      gauss_N: {type: array, minItems: 1, items: {type: integer, minimum: 2}}
      gauss_M: {type: array, minItems: 1, items: {type: integer, minimum: 1}}
      coarse_resolution: {$ref: '#/definitions/accurate_resolution'}
      reference: {$ref: '#/definitions/reference_resolution'}
  errata:
    description: the printed forms of Appendix A against the intended scheme, at one point of the Fig. 4 scene
    type: object
    additionalProperties: false
    required: [stiffness_ratio, d, N, M, a, pz_N]
    properties:
      stiffness_ratio: {$ref: '#/definitions/positive', description: E1/E2}
      d: {$ref: '#/definitions/shape_parameter'}
      N: {type: integer, minimum: 2, description: uniform intervals of the scheme}
      M: {type: integer, minimum: 1, description: 2M Gauss points per interval}
      a:
        $ref: '#/definitions/positive'
        description: contact radius (units of the scene's a) at which Delta = 1/(2N) is tried
      pz_N:
        type: array
        minItems: 1
        items: {type: integer, minimum: 2}
        description: N of the (A12) end-weight study
  cost:
    type: object
    additionalProperties: false
    required: [stiffness_ratio, d, repeats, cold_repeats, accurate_steps, paper_N, paper_M, generic_steps, targets, reference,
      sweep_repeats]
    properties:
      stiffness_ratio: {$ref: '#/definitions/positive'}
      d: {$ref: '#/definitions/shape_parameter'}
      repeats: {$ref: '#/definitions/repeats'}
      cold_repeats: {$ref: '#/definitions/repeats'}
      accurate_steps: {type: array, minItems: 1, items: {type: integer, minimum: 2, maximum: 24}}
      paper_N: {type: array, minItems: 1, items: {type: integer, minimum: 2}}
      paper_M: {type: integer, minimum: 1}
      generic_steps: {type: array, minItems: 1, items: {type: integer, minimum: 2, maximum: 12}}
      targets:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      reference: {$ref: '#/definitions/reference_resolution'}
      sweep_repeats: {$ref: '#/definitions/repeats'}
definitions:
  paper_resolution:
    type: object
    additionalProperties: false
    required: [N, M]
    properties:
      N: {type: integer, minimum: 2}
      M: {type: integer, minimum: 1}
      pz_rule: {enum: [exact, trapezoid, literal]}
  reference_resolution:
    description: the accurate discretization errors are measured against (levels, order, coarse; no error control)
    type: object
    additionalProperties: false
    required: [levels, order, coarse]
    properties:
      levels: {type: integer, minimum: 2, maximum: 30}
      order: {type: integer, minimum: 2, maximum: 30}
      coarse: {type: integer, minimum: 1}
