# Definitions shared by the topic schemas of this folder (<section>.schema.yaml,
# one per top-level section of config/config.yaml); bindercontact.replication.config
# joins them into one JSON schema (draft 7), where "#/definitions/<name>" resolves.
definitions:
  accurate_resolution:
    type: object
    additionalProperties: false
    properties:
      levels: {type: integer, minimum: 2, maximum: 30}
      order: {type: integer, minimum: 2, maximum: 30}
      grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      coarse: {type: integer, minimum: 0}
      rtol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  count: {type: integer, minimum: 2}
  d_grid: {type: array, minItems: 1, items: {$ref: '#/definitions/shape_parameter'}}
  fem_radius:
    description: radius L/a of the FEM's particle domain (the library allows 10 to 1e6)
    type: number
    minimum: 10
    maximum: 1000000.0
  fem_grading: {type: number, exclusiveMinimum: 0, maximum: 0.7}
  poisson_ratio: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5}
  positive: {type: number, exclusiveMinimum: 0}
  positive_grid: {type: array, minItems: 1, items: {$ref: '#/definitions/positive'}}
  ratio_axis:
    description: 'E1/E2 values: a list, or {lo, hi, n} for a log-spaced grid'
    oneOf:
    - {$ref: '#/definitions/positive_grid'}
    - type: object
      additionalProperties: false
      required: [lo, hi, n]
      properties:
        lo: {$ref: '#/definitions/positive'}
        hi: {$ref: '#/definitions/positive'}
        n: {type: integer, minimum: 2}
  repeats: {type: integer, minimum: 1}
  shape_parameter: {type: number, minimum: 0, exclusiveMaximum: 1}
