# Schema of the config section `scene` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: The paper's Fig. 4 scene.
type: object
additionalProperties: false
required: [h0_over_a, nu1, d]
properties:
  h0_over_a: {type: number, exclusiveMinimum: 0, maximum: 1, description: binder thickness h0/a}
  nu1:
    $ref: '#/definitions/poisson_ratio'
    description: particle Poisson ratio (-1 < nu1 < 0.5)
  d: {$ref: '#/definitions/d_grid'}
