# Schema of the config section `hfunc` (its own definitions below; shared ones in
# definitions.schema.yaml).
description: hfunc stage, H(d).
type: object
additionalProperties: false
required: [n_d, d_max, coarse_n, check_resolution]
properties:
  n_d:
    type: integer
    minimum: 7
    description: Chebyshev points in d for the fit (>= 7 for 6 coefficients)
  d_max:
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
    description: largest shape parameter d (0 < d_max < 1)
  coarse_n:
    type: array
    minItems: 1
    items: {type: integer, minimum: 1}
    description: point counts of the coarse rules tested as the fit's origin
  check_resolution:
    description: the finer resolution of H(d) for its error estimate (closed_form.H_integral levels, n)
    type: object
    additionalProperties: false
    required: [levels, n]
    properties:
      levels: {type: integer, minimum: 1, maximum: 60}
      n: {type: integer, minimum: 2, maximum: 60}
