# Schema of the config section `bounds` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: bounds stage, b1/b2 and Appendix B.
type: object
additionalProperties: false
required: [n_d, d_max, n_rho, n_t, definition_points, punch_radius, eq38_d, summary_nu1]
properties:
  n_d: {$ref: '#/definitions/count'}
  d_max:
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
    description: largest shape parameter d (0 < d_max < 1)
  n_rho: {$ref: '#/definitions/count'}
  n_t: {$ref: '#/definitions/count'}
  definition_points:
    description: (rho/a, d) points at which (B1) is checked against the definition (27)
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [rho, d]
      properties:
        rho: {type: number, minimum: 0, maximum: 1}
        d: {$ref: '#/definitions/shape_parameter'}
  punch_radius:
    $ref: '#/definitions/positive'
    description: contact radius at which the printed p2 of (22) is integrated
  eq38_d: {$ref: '#/definitions/d_grid', description: shape parameters of the (38) check}
  summary_nu1:
    description: nu1 at which the factor 2/(2 - nu1) of (35) is reported
    type: array
    minItems: 1
    items: {$ref: '#/definitions/poisson_ratio'}
