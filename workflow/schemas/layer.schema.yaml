# Schema of the config section `layer` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: 'the edge-aware layer model: its validation against FEM (normal, tangential) and its tables'
type: object
additionalProperties: false
required: [validation, table]
properties:
  validation:
    type: object
    additionalProperties: false
    required: [normal, tangential]
    properties:
      normal:
        description: held-out validation of the edge-aware layer model against FEM, chunked
        type: object
        additionalProperties: false
        required: [n_points, seed, h0_over_a_range, nu2_range, log10_ratio_range, d_range, nu1_range, grading, L,
          modes, lens_modes, mode_study, n_chunks]
        properties:
          n_points:
            type: integer
            minimum: 1
            description: held-out points drawn at random over the box
          seed: {type: integer, minimum: 0}
          h0_over_a_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: '#/definitions/positive'}}
          nu2_range:
            type: array
            minItems: 2
            maxItems: 2
            items: {$ref: '#/definitions/poisson_ratio'}
          log10_ratio_range:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: number, minimum: -6, maximum: 6}
            description: log10 of E1/M2
          d_range:
            type: array
            minItems: 2
            maxItems: 2
            items: {$ref: '#/definitions/shape_parameter'}
          nu1_range:
            type: array
            minItems: 2
            maxItems: 2
            items: {$ref: '#/definitions/poisson_ratio'}
          grading: {$ref: '#/definitions/fem_grading'}
          L: {$ref: '#/definitions/fem_radius', description: truncation radius L/a of the FEM}
          modes:
            type: integer
            minimum: 3
            maximum: 12
            description: binder modes served (estimate from modes - 2)
          lens_modes: {type: integer, minimum: 0, maximum: 6}
          mode_study: {type: array, minItems: 1, items: {type: integer, minimum: 0, maximum: 12}}
          n_chunks: {type: integer, minimum: 1, description: jobs the points are split into}
      tangential:
        description: held-out validation of the tangential layer model against mode-1 FEM, chunked
        type: object
        additionalProperties: false
        required: [n_points, seed, h0_over_a_range, nu2_range, log10_ratio_range, d_range, nu1_range, grading, L,
          modes, lens_modes, mode_study, n_chunks]
        properties:
          n_points:
            type: integer
            minimum: 1
            description: held-out points drawn at random over the box
          seed: {type: integer, minimum: 0}
          h0_over_a_range: {type: array, minItems: 2, maxItems: 2, items: {$ref: '#/definitions/positive'}}
          nu2_range:
            type: array
            minItems: 2
            maxItems: 2
            items: {$ref: '#/definitions/poisson_ratio'}
          log10_ratio_range:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: number, minimum: -6, maximum: 6}
            description: log10 of G1/G2
          d_range:
            type: array
            minItems: 2
            maxItems: 2
            items: {$ref: '#/definitions/shape_parameter'}
          nu1_range:
            type: array
            minItems: 2
            maxItems: 2
            items: {$ref: '#/definitions/poisson_ratio'}
          grading: {$ref: '#/definitions/fem_grading'}
          L: {$ref: '#/definitions/fem_radius', description: truncation radius L/a of the FEM}
          modes:
            type: integer
            minimum: 3
            maximum: 12
            description: binder modes served (estimate from modes - 2)
          lens_modes: {type: integer, minimum: 0, maximum: 6}
          mode_study: {type: array, minItems: 1, items: {type: integer, minimum: 0, maximum: 12}}
          n_chunks: {type: integer, minimum: 1, description: jobs the points are split into}
  table:
    description: 'the layer model''s table (bindercontact.fastlaw.layer_interpolated): nodes, chunks, bound, validation'
    type: object
    additionalProperties: false
    required: [counts, n_chunks, calibration_points, calibration_seed, factor, layer_margin, n_points, seed, timed_contacts,
      timed_repeats, slice]
    properties:
      counts:
        type: object
        additionalProperties: false
        required: [normal, tangential]
        properties:
          normal:
            type: object
            additionalProperties: false
            required: [h0_over_a, nu2, log10_ratio, d, nu1]
            properties:
              h0_over_a: {type: integer, minimum: 2}
              nu2: {type: integer, minimum: 2}
              log10_ratio: {type: integer, minimum: 2}
              d: {type: integer, minimum: 2}
              nu1: {type: integer, minimum: 2}
          tangential:
            type: object
            additionalProperties: false
            required: [h0_over_a, nu2, log10_ratio, d, nu1]
            properties:
              h0_over_a: {type: integer, minimum: 2}
              nu2: {type: integer, minimum: 2}
              log10_ratio: {type: integer, minimum: 2}
              d: {type: integer, minimum: 2}
              nu1: {type: integer, minimum: 2}
      n_chunks: {type: integer, minimum: 1}
      calibration_points: {type: integer, minimum: 1}
      calibration_seed: {type: integer, minimum: 0}
      factor: {type: number, minimum: 1}
      layer_margin: {type: number, minimum: 0}
      n_points: {type: integer, minimum: 1}
      seed: {type: integer, minimum: 0}
      timed_contacts:
        type: integer
        minimum: 1
        description: contacts of each timed call of the tabulated law
      timed_repeats: {type: integer, minimum: 1, description: timed calls (median taken)}
      slice:
        description: the seeded sample of the table's nodes the default build rebuilds and compares
        type: object
        additionalProperties: false
        required: [n_nodes, seed]
        properties:
          n_nodes: {type: integer, minimum: 1, description: nodes per problem}
          seed: {type: integer, minimum: 0}
