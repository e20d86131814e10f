# Schema of the config section `tangential` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: 'stage tangential: the tangential compliance (sweep, coupling, derivation, convergence, cost)'
type: object
additionalProperties: false
required: [sweep, coupling, derivation, convergence, cost]
properties:
  sweep:
    type: object
    additionalProperties: false
    required: [stiffness_ratio, extreme_stiffness_ratio, resolution]
    properties:
      stiffness_ratio: {$ref: '#/definitions/ratio_axis'}
      extreme_stiffness_ratio: {$ref: '#/definitions/positive_grid'}
      resolution: {$ref: '#/definitions/tangential_resolution'}
  coupling:
    type: object
    additionalProperties: false
    required: [nu1, stiffness_ratio, d, fit_max_nu, resolution]
    properties:
      nu1:
        type: array
        minItems: 3
        items: {type: number, minimum: 0, exclusiveMaximum: 0.5}
      stiffness_ratio: {$ref: '#/definitions/positive_grid'}
      d: {$ref: '#/definitions/d_grid'}
      fit_max_nu: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.5}
      resolution: {$ref: '#/definitions/tangential_resolution'}
  derivation:
    type: object
    additionalProperties: false
    required: [stiffness_ratio, d, rho_points, phi_points, nu_points, resolution, hemisphere_radii, mindlin_r, n_angle]
    properties:
      stiffness_ratio: {$ref: '#/definitions/positive'}
      d: {$ref: '#/definitions/d_grid'}
      rho_points:
        type: array
        minItems: 1
        items: {type: number, minimum: 0, exclusiveMaximum: 1}
      phi_points:
        type: array
        minItems: 1
        items: {type: number, minimum: 0, maximum: 6.283185307179586}
      nu_points:
        type: array
        minItems: 1
        items: {type: number, minimum: 0, exclusiveMaximum: 0.5}
      resolution: {$ref: '#/definitions/tangential_resolution'}
      hemisphere_radii:
        type: array
        minItems: 1
        items: {$ref: '#/definitions/positive'}
        description: radii of the hemispheres about Cerruti's point force
      mindlin_r:
        type: array
        minItems: 1
        items: {type: number, minimum: 0, exclusiveMaximum: 1}
        description: r/a at which Mindlin's traction is checked
      n_angle: {type: integer, minimum: 16, description: points of the trapezoidal rule of f_x}
  convergence:
    type: object
    additionalProperties: false
    required: [cases, levels, orders, fixed_order, fixed_levels, modes, mesh_modes, modes_reference, reference]
    properties:
      cases: {type: array, minItems: 1, items: {$ref: '#/definitions/tangential_case'}}
      levels: {type: array, minItems: 2, items: {type: integer, minimum: 1, maximum: 60}}
      orders: {type: array, minItems: 2, items: {type: integer, minimum: 2, maximum: 40}}
      fixed_order: {type: integer, minimum: 2, maximum: 40}
      fixed_levels: {type: integer, minimum: 1, maximum: 60}
      modes: {type: array, minItems: 2, items: {type: integer, minimum: 1, maximum: 24}}
      mesh_modes: {type: integer, minimum: 1, maximum: 24}
      modes_reference:
        type: integer
        minimum: 2
        maximum: 24
        description: modes of the reference of the modes study (above every value of modes)
      reference: {$ref: '#/definitions/tangential_resolution'}
  cost:
    type: object
    additionalProperties: false
    required: [case, resolutions, repeats, point_stiffness_ratio, reference]
    properties:
      case: {$ref: '#/definitions/tangential_case'}
      resolutions:
        type: array
        minItems: 1
        items:
          type: array
          minItems: 2
          maxItems: 2
          items: {type: integer, minimum: 1, maximum: 60}
      repeats: {$ref: '#/definitions/repeats'}
      point_stiffness_ratio: {$ref: '#/definitions/positive_grid'}
      reference: {$ref: '#/definitions/tangential_resolution'}
definitions:
  tangential_case:
    type: object
    additionalProperties: false
    required: [stiffness_ratio, h0_over_a, d, nu1]
    properties:
      stiffness_ratio: {$ref: '#/definitions/positive'}
      h0_over_a: {type: number, exclusiveMinimum: 0, maximum: 1}
      d: {$ref: '#/definitions/shape_parameter'}
      nu1: {type: number, minimum: 0, exclusiveMaximum: 0.5}
  tangential_resolution:
    type: object
    additionalProperties: false
    properties:
      levels: {type: integer, minimum: 1, maximum: 60}
      order: {type: integer, minimum: 2, maximum: 40}
      grading: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      interior: {type: integer, minimum: 1, maximum: 50}
      modes: {type: integer, minimum: 1, maximum: 24}
      tol: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
