# Schema of the config section `kernel` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: kernel stage, the k-grid of I(k) and I_a(k).
type: object
additionalProperties: false
required: [n_linear, n_log, min_gap]
properties:
  n_linear: {$ref: '#/definitions/count', description: 'uniform points on [0, 0.9]'}
  n_log: {$ref: '#/definitions/count', description: points with 1-k log-spaced from 0.1}
  min_gap: {type: number, exclusiveMinimum: 0, maximum: 0.01, description: smallest 1 - k}
