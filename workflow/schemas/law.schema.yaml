# Schema of the config section `law` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: 'the contact law that chooses its model: the modelling-error envelopes and the model-choice map'
type: object
additionalProperties: false
required: [envelope, model_choice]
properties:
  envelope:
    description: 'modelling-error envelope of the reduced models: nodes, grids maximized over, margin, validation'
    type: object
    additionalProperties: false
    required: [h0_over_a, nu2, log10_ratio, d, nu1, margin, n_points, seed]
    properties:
      h0_over_a: {type: array, minItems: 2, items: {$ref: '#/definitions/positive'}}
      nu2: {type: array, minItems: 2, items: {type: number, minimum: 0, maximum: 0.45}}
      log10_ratio: {type: array, minItems: 2, items: {type: number}}
      d: {type: array, minItems: 1, items: {$ref: '#/definitions/shape_parameter'}}
      nu1: {type: array, minItems: 1, items: {$ref: '#/definitions/poisson_ratio'}}
      margin: {type: number, minimum: 0}
      n_points: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
  model_choice:
    description: 'the contact law that chooses its model: tolerances and the map''s grid'
    type: object
    additionalProperties: false
    required: [tolerances, nu2, h0_over_a_range, n_h0_over_a, log10_ratio_range, n_log10_ratio, d, nu1]
    properties:
      tolerances:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      nu2: {type: array, minItems: 1, items: {type: number, minimum: 0, maximum: 0.45}}
      h0_over_a_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: '#/definitions/positive'}}
      n_h0_over_a: {$ref: '#/definitions/count'}
      log10_ratio_range: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
      n_log10_ratio: {$ref: '#/definitions/count'}
      d: {$ref: '#/definitions/shape_parameter'}
      nu1: {$ref: '#/definitions/poisson_ratio'}
