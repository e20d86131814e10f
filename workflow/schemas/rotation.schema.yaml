# Schema of the config section `rotation` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: 'the joint against rotation: the twisting stiffness (torsion FEM and the closed form)'
type: object
additionalProperties: false
required: [twisting]
properties:
  twisting:
    description: The torsion FEM against its limits and its convergence; the closed form C1t + C2t against it.
    type: object
    additionalProperties: false
    required: [h0_over_a, d, stiffness_ratio, grading, L, stiff_binder, rigid_particle, convergence]
    properties:
      h0_over_a: {$ref: '#/definitions/positive_grid', description: h0/a of the box}
      d: {$ref: '#/definitions/d_grid', description: d of the box}
      stiffness_ratio: {$ref: '#/definitions/positive_grid', description: G1/G2 of the box}
      grading: {$ref: '#/definitions/fem_grading', description: the FEM's mesh grading (all parts but convergence)}
      L: {$ref: '#/definitions/fem_radius', description: truncation radius L/a of the particle}
      stiff_binder:
        description: the joint with a binder much stiffer than the particle (G1/G2 << 1), against Reissner-Sagoci
        $ref: '#/definitions/twist_joint'
      rigid_particle:
        description: 'the binder alone (G1 = inf): its thicknesses, and the curved layer''s d (the flat layer, d = 0, is solved beside it)'
        type: object
        additionalProperties: false
        required: [h0_over_a, d]
        properties:
          h0_over_a: {type: array, minItems: 2, items: {$ref: '#/definitions/positive'}}
          d: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      convergence:
        description: one joint at several mesh gradings
        type: object
        additionalProperties: false
        required: [h0_over_a, d, stiffness_ratio, gradings]
        properties:
          h0_over_a: {$ref: '#/definitions/positive'}
          d: {$ref: '#/definitions/shape_parameter'}
          stiffness_ratio: {$ref: '#/definitions/positive', description: G1/G2}
          gradings: {type: array, minItems: 3, items: {$ref: '#/definitions/fem_grading'}}
definitions:
  twist_joint:
    type: object
    additionalProperties: false
    required: [h0_over_a, d, stiffness_ratio]
    properties:
      h0_over_a: {$ref: '#/definitions/positive'}
      d: {$ref: '#/definitions/shape_parameter'}
      stiffness_ratio: {$ref: '#/definitions/positive', description: G1/G2}
