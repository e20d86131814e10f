# Schema of the config section `adequacy` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: 'the reduced models against FEM: the normal sweep, the tangential sweep, the cost, the larger map'
type: object
additionalProperties: false
required: [normal, tangential, cost, map]
properties:
  normal:
    description: FEM reference against the reduced model (7).
    type: object
    additionalProperties: false
    required: [h0_over_a, nu2, stiffness_ratio, d, thin_h0_over_a, convergence_point, gradings, radii, grading, L, check_grading,
      convergence_L_grading]
    properties:
      h0_over_a: {$ref: '#/definitions/positive_grid', description: h0/a of the sweep}
      nu2: {type: array, minItems: 1, items: {$ref: '#/definitions/poisson_ratio'}}
      stiffness_ratio: {$ref: '#/definitions/positive_grid', description: E1/M2 of the sweep}
      d: {$ref: '#/definitions/d_grid'}
      thin_h0_over_a: {type: array, minItems: 2, items: {$ref: '#/definitions/positive'}}
      convergence_point: {$ref: '#/definitions/joint'}
      gradings: {type: array, minItems: 2, items: {$ref: '#/definitions/fem_grading'}}
      radii: {type: array, minItems: 2, items: {$ref: '#/definitions/fem_radius'}}
      grading: {$ref: '#/definitions/fem_grading'}
      L: {$ref: '#/definitions/fem_radius', description: truncation radius L/a of the particle}
      check_grading: {$ref: '#/definitions/fem_grading'}
      convergence_L_grading: {$ref: '#/definitions/fem_grading'}
  tangential:
    description: mode-1 FEM reference against the reduced tangential model (10)-(14) and (43)
    type: object
    additionalProperties: false
    required: [h0_over_a, nu2, stiffness_ratio, d, grading, L]
    properties:
      h0_over_a: {$ref: '#/definitions/positive_grid', description: h0/a of the sweep}
      nu2: {type: array, minItems: 1, items: {$ref: '#/definitions/poisson_ratio'}}
      stiffness_ratio: {$ref: '#/definitions/positive_grid', description: G1/G2 of the sweep}
      d: {$ref: '#/definitions/d_grid'}
      grading: {$ref: '#/definitions/fem_grading'}
      L: {$ref: '#/definitions/fem_radius', description: truncation radius L/a of the particle}
  cost:
    description: Timing of each model at one joint (median of repeats).
    type: object
    additionalProperties: false
    required: [point, grading, target_grading, L, repeats_closed, repeats_reduced, repeats_fem]
    properties:
      point: {$ref: '#/definitions/joint'}
      grading: {$ref: '#/definitions/fem_grading'}
      target_grading: {$ref: '#/definitions/fem_grading'}
      L: {$ref: '#/definitions/fem_radius', description: truncation radius L/a of the particle}
      repeats_closed: {$ref: '#/definitions/repeats'}
      repeats_reduced: {$ref: '#/definitions/repeats'}
      repeats_fem: {$ref: '#/definitions/repeats'}
  map:
    description: The larger FEM map (target adequacy_map).
    type: object
    additionalProperties: false
    required: [h0_over_a, nu2, stiffness_ratio, d, grading, L]
    properties:
      h0_over_a: {$ref: '#/definitions/positive_grid'}
      nu2: {type: array, minItems: 1, items: {$ref: '#/definitions/poisson_ratio'}}
      stiffness_ratio: {$ref: '#/definitions/positive_grid'}
      d: {$ref: '#/definitions/d_grid'}
      grading: {$ref: '#/definitions/fem_grading'}
      L: {$ref: '#/definitions/fem_radius'}
definitions:
  joint:
    type: object
    additionalProperties: false
    required: [h0_over_a, nu2, stiffness_ratio, d]
    properties:
      h0_over_a: {$ref: '#/definitions/positive'}
      nu2: {$ref: '#/definitions/poisson_ratio'}
      stiffness_ratio: {$ref: '#/definitions/positive'}
      d: {$ref: '#/definitions/shape_parameter'}
