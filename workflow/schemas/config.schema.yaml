$schema: "http://json-schema.org/draft-07/schema#"
description: Configuration of the bindercontact replication workflow.
type: object
additionalProperties: false
required: [kernel, hfunc, bounds, plot]
definitions:
  count:
    type: integer
    minimum: 2
  shape_parameter:
    type: number
    minimum: 0
    exclusiveMaximum: 1
properties:
  kernel:
    description: Stage 1, the k-grid of I(k) and I_a(k).
    type: object
    additionalProperties: false
    required: [n_linear, n_log, min_gap]
    properties:
      n_linear: {$ref: "#/definitions/count", description: "uniform points on [0, 0.9]"}
      n_log: {$ref: "#/definitions/count", description: "points with 1-k log-spaced from 0.1"}
      min_gap: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: "smallest 1 - k"}
  hfunc:
    description: Stage 2, H(d).
    type: object
    additionalProperties: false
    required: [n_d, d_max, coarse_n]
    properties:
      n_d: {type: integer, minimum: 7, description: "Chebyshev points in d for the fit (>= 7 for 6 coefficients)"}
      d_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "largest shape parameter d (0 < d_max < 1)"}
      coarse_n:
        type: array
        minItems: 1
        items: {type: integer, minimum: 1}
        description: point counts of the coarse rules tested as the fit's origin
  bounds:
    description: Stage 3, b1/b2 and Appendix B.
    type: object
    additionalProperties: false
    required: [n_d, d_max, n_rho, n_t]
    properties:
      n_d: {$ref: "#/definitions/count"}
      d_max: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "largest shape parameter d (0 < d_max < 1)"}
      n_rho: {$ref: "#/definitions/count"}
      n_t: {$ref: "#/definitions/count"}
  plot:
    description: Figure settings only (changing them redraws figures, nothing else).
    type: object
    additionalProperties: false
    required: [dpi]
    properties:
      dpi: {type: integer, minimum: 50, maximum: 600}
