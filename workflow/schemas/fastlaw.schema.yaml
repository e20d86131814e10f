# Schema of the config section `fastlaw` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: 'The fast laws. tables and corrected: the settings of the package data (target fastlaw_tables rebuilds them);
  slice: the pieces and refits the default run rebuilds and compares with the package data; validation: held-out points of
  the default run; cost: the DEM-scale benchmark.

  '
type: object
additionalProperties: false
required: [tables, corrected, slice, validation, cost]
properties:
  tables:
    type: object
    additionalProperties: false
    required: [normal, tangential]
    properties:
      normal:
        allOf:
        - {$ref: '#/definitions/fastlaw_table'}
        - properties:
            pieces:
              items:
                type: object
                additionalProperties: false
                required: [n_s, n_d]
                properties: {n_s: {$ref: '#/definitions/node_count'}, n_d: {$ref: '#/definitions/node_count'}}
            resolution: {$ref: '#/definitions/normal_table_resolution'}
            validation: {properties: {reference: {$ref: '#/definitions/accurate_resolution'}}}
      tangential:
        allOf:
        - {$ref: '#/definitions/fastlaw_table'}
        - properties:
            pieces:
              items:
                type: object
                additionalProperties: false
                required: [n_s, n_d, n_gamma]
                properties:
                  n_s: {$ref: '#/definitions/node_count'}
                  n_d: {$ref: '#/definitions/node_count'}
                  n_gamma: {$ref: '#/definitions/node_count'}
            resolution: {$ref: '#/definitions/graded_tangential_resolution'}
            validation: {properties: {reference: {$ref: '#/definitions/graded_tangential_resolution'}}}
  corrected:
    type: object
    additionalProperties: false
    required: [normal, tangential, bound_factor, scan]
    properties:
      normal:
        allOf:
        - {$ref: '#/definitions/corrected_fit'}
        - {properties: {resolution: {$ref: '#/definitions/normal_table_resolution'}}}
      tangential:
        allOf:
        - {$ref: '#/definitions/corrected_fit'}
        - {properties: {resolution: {$ref: '#/definitions/graded_tangential_resolution'}}}
      bound_factor: {type: number, minimum: 1, maximum: 100}
      scan: {$ref: '#/definitions/fastlaw_points'}
  slice:
    type: object
    additionalProperties: false
    required: [normal, tangential, refit]
    properties:
      normal: {type: array, items: {type: integer, minimum: 0}}
      tangential: {type: array, items: {type: integer, minimum: 0}}
      refit: {type: array, uniqueItems: true, items: {enum: [normal, tangential]}}
  validation:
    type: object
    additionalProperties: false
    required: [normal, tangential]
    properties:
      normal:
        type: object
        additionalProperties: false
        required: [boxes, reference]
        properties:
          boxes: {$ref: '#/definitions/fastlaw_sets'}
          reference: {$ref: '#/definitions/accurate_resolution'}
      tangential:
        type: object
        additionalProperties: false
        required: [boxes, reference]
        properties:
          boxes: {$ref: '#/definitions/fastlaw_sets'}
          reference: {$ref: '#/definitions/graded_tangential_resolution'}
  cost:
    type: object
    additionalProperties: false
    required: [contacts, seed, box, repeats, solver_points, reference]
    properties:
      contacts: {type: integer, minimum: 1, maximum: 10000000}
      seed: {type: integer, minimum: 0}
      box: {$ref: '#/definitions/fastlaw_box'}
      repeats: {$ref: '#/definitions/repeats'}
      solver_points:
        type: object
        additionalProperties: false
        required: [normal, tangential]
        properties:
          normal: {type: integer, minimum: 1, maximum: 10000}
          tangential: {type: integer, minimum: 1, maximum: 10000}
      reference:
        type: object
        additionalProperties: false
        required: [normal, tangential]
        properties:
          normal: {$ref: '#/definitions/accurate_resolution'}
          tangential: {$ref: '#/definitions/graded_tangential_resolution'}
definitions:
  corrected_fit:
    description: 'fit of a corrected form: grid of compliance fractions t = 1/(1 + exp(-u)) by d by nu1, digits kept, solver
      resolution'
    type: object
    additionalProperties: false
    required: [grid, digits, resolution]
    properties:
      grid:
        type: object
        additionalProperties: false
        required: [u, d, nu1]
        properties:
          u:
            type: object
            additionalProperties: false
            required: [lo, hi, n]
            properties:
              lo: {type: number, minimum: -40, maximum: 40}
              hi: {type: number, minimum: -40, maximum: 40}
              n: {type: integer, minimum: 2, maximum: 10000}
          d:
            type: object
            additionalProperties: false
            required: [lo, hi, n]
            properties:
              lo: {$ref: '#/definitions/shape_parameter'}
              hi: {$ref: '#/definitions/shape_parameter'}
              n: {type: integer, minimum: 2, maximum: 1000}
          nu1:
            type: array
            minItems: 1
            items: {type: number, minimum: 0, exclusiveMaximum: 0.5}
      digits: {type: integer, minimum: 1, maximum: 17}
      resolution: {type: object}
  fastlaw_box:
    description: 'a box of physical inputs (E2 = G2 = a = 1): log10 of E1/E2 (G1/G2), log10 h0/a, d, nu1, each [lo, hi]; face_fraction
      of the points put on a face'
    type: object
    additionalProperties: false
    required: [log10_modulus_ratio, log10_h0_over_a, d, nu1, face_fraction]
    properties:
      log10_modulus_ratio: {$ref: '#/definitions/log10_range'}
      log10_h0_over_a: {$ref: '#/definitions/log10_range'}
      d:
        type: array
        minItems: 2
        maxItems: 2
        items: {$ref: '#/definitions/shape_parameter'}
      nu1:
        type: array
        minItems: 2
        maxItems: 2
        items: {$ref: '#/definitions/poisson_ratio'}
      face_fraction: {type: number, minimum: 0, maximum: 1}
  fastlaw_points:
    description: n seeded random points of a box
    type: object
    additionalProperties: false
    required: [n, seed, box]
    properties:
      n: {type: integer, minimum: 1, maximum: 100000000}
      seed: {type: integer, minimum: 0}
      box: {$ref: '#/definitions/fastlaw_box'}
  fastlaw_sets:
    description: validation sets by name (lower-case letters; 'corners' is reserved for the piece-edge points)
    type: object
    minProperties: 1
    propertyNames: {pattern: '^[a-z]+$', not: {const: corners}}
    additionalProperties: {$ref: '#/definitions/fastlaw_points'}
  fastlaw_table:
    description: 'a table: piece edges in s = log10 eps (strictly increasing, one more than the pieces), Chebyshev nodes per
      piece and axis, solver resolution, validation design (random sets, the corners at every piece edge, reference resolution,
      bound factor, reference points per job)

      '
    type: object
    additionalProperties: false
    required: [edges, pieces, resolution, validation]
    properties:
      edges: {type: array, minItems: 2, items: {type: number, minimum: -30, maximum: 30}}
      pieces: {type: array, minItems: 1}
      resolution: {type: object}
      validation:
        type: object
        additionalProperties: false
        required: [boxes, corners, reference, bound_factor, chunk_points]
        properties:
          boxes: {$ref: '#/definitions/fastlaw_sets'}
          corners:
            type: object
            additionalProperties: false
            required: [d, nu1]
            properties:
              d: {$ref: '#/definitions/d_grid'}
              nu1: {type: array, minItems: 1, items: {$ref: '#/definitions/poisson_ratio'}}
          reference: {type: object}
          bound_factor: {type: number, minimum: 1, maximum: 100}
          chunk_points: {type: integer, minimum: 1, maximum: 100000}
  graded_tangential_resolution:
    description: resolution of the tangential vector model, levels per point base_levels + levels_per_decade * ceil(log10(1/kappa_min)),
      capped
    type: object
    additionalProperties: false
    required: [order, grading, interior, base_levels, levels_per_decade, max_levels]
    properties:
      order: {type: integer, minimum: 2, maximum: 40}
      grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      interior: {type: integer, minimum: 1, maximum: 50}
      base_levels: {type: integer, minimum: 1, maximum: 60}
      levels_per_decade: {type: integer, minimum: 0, maximum: 10}
      max_levels: {type: integer, minimum: 1, maximum: 60}
  log10_range:
    description: '[lo, hi] of a log10-uniform coordinate'
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, minimum: -100, maximum: 100}
  node_count: {type: integer, minimum: 1, maximum: 64}
  normal_table_resolution:
    description: resolution of bindercontact.reduced.normal.accurate_operator
    type: object
    additionalProperties: false
    required: [levels, order, grading, coarse]
    properties:
      levels: {type: integer, minimum: 2, maximum: 30}
      order: {type: integer, minimum: 2, maximum: 30}
      grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      coarse: {type: integer, minimum: 0, maximum: 10}
