# The layer stage: the edge-aware layer model against FEM and its tables. Three claims
# sets: the main set (normal, held-out FEM points), "tangential" (the same against
# mode-1 FEM) and "table" (the model at closed-form cost, bindercontact.fastlaw.layer_interpolated).
- id: layer-normal-target
  stage: layer
  where: "eqs. (5), (6) (the uniaxial-strain binder and the normal-pressure-only particle that the model replaces)"
  statement: "a binder model with its free edge and the interface shear reaches full elasticity at integral-equation cost"
  paper_value: "not in the paper (eq. (7) is within 5 % of FEM only for thin binders)"
  method: "held-out points uniform over h0/a, nu2, log10(E1/M2), d, nu1: layer model (default modes) against FEM, FEM's error estimate added"
  tolerance: "reproduced if every held-out point is within 0.5 % (goal 0.3 %)"
  criteria: {tolerance: 0.005}
- id: layer-normal-band
  stage: layer
  where: "eqs. (5), (6)"
  statement: "the layer model's error estimate |C(n) - C(n-2)|/C, with FEM's, bounds its error"
  paper_value: "not in the paper"
  method: "held-out points: |C/C_fem - 1| against the layer estimate + FEM's estimate"
  tolerance: "reproduced if the band covers every held-out point"
- id: layer-normal-modes
  stage: layer
  where: "eq. (5)"
  statement: "the Kantorovich expansion converges to elasticity as modes are added"
  paper_value: "not in the paper"
  method: "held-out points: |C/C_fem - 1| of the layer model at each number of binder modes of the study"
  tolerance: "reproduced if the error falls (within FEM's estimate) with every added mode at every point"

# The edge-aware tangential layer model (a Kantorovich binder and lens in mode 1 on the
# exact half-space, the particle's tilt from the moment balance) against mode-1 FEM on
# held-out points drawn at random over the box. Judged by judge_layer_tangential_claims
# from the gathered layer_tangential validation chunks alone.
- id: layer-tangential-target
  stage: layer
  set: tangential
  where: "eqs. (10)-(14) (the simple-shear binder and the tangential-traction-only particle that the model replaces)"
  statement: "a binder model with its free edge, the interface moment and the particle's tilt reaches mode-1 elasticity at integral-equation cost"
  paper_value: "not in the paper (the reduced tangential model is 1-26 % too stiff against mode-1 FEM)"
  method: "held-out points uniform over h0/a, nu2, log10(G1/G2), d, nu1: tangential layer model (default modes) against mode-1 FEM, FEM's error estimate added"
  tolerance: "reproduced if every held-out point is within 0.5 % (goal 0.3 %)"
  criteria: {tolerance: 0.005}
- id: layer-tangential-band
  stage: layer
  set: tangential
  where: "eqs. (10)-(14)"
  statement: "the tangential layer model's error estimate |C(n) - C(n-2)|/C, with FEM's, bounds its error"
  paper_value: "not in the paper"
  method: "held-out points: |C/C_fem - 1| against the layer estimate + FEM's estimate"
  tolerance: "reproduced if the band covers every held-out point"
- id: layer-tangential-modes
  stage: layer
  set: tangential
  where: "eq. (11)"
  statement: "the mode-1 Kantorovich expansion converges to elasticity as modes are added"
  paper_value: "not in the paper"
  method: "held-out points: |C/C_fem - 1| of the tangential layer model at each number of binder modes of the study"
  tolerance: "reproduced if the error falls (within FEM's estimate) with every added mode at every point"
- id: layer-table-normal
  stage: layer
  set: table
  where: "not in the paper"
  statement: "the normal layer model at closed-form cost (reduced model times a tabulated correction) stays within its stated bound of the layer model"
  paper_value: "not in the paper"
  method: "random points of the box (seed not used to build the table or set its bound): |C_table/C_layer - 1| against the table's bound, the layer bound 2 x estimate + 1e-4 against its tabulated value; the package table against the layer model recomputed at a seeded slice of its nodes (config layer.table.slice; the full rebuild is the target layer_tables), where Chebyshev interpolation is exact"
  tolerance: "reproduced if every held-out point is within both parts of the bound, the package table gives the rebuilt q at the slice's nodes to 5e-10 and its layer bound nodes to 2e-9 (the largest spreads measured over BLAS kernels, 4.0e-11 and 1.3e-10, times 10, rounded up)"
- id: layer-table-tangential
  stage: layer
  set: table
  where: "not in the paper"
  statement: "the tangential layer model at closed-form cost (reduced model times a tabulated correction) stays within its stated bound of the layer model"
  paper_value: "not in the paper"
  method: "random points of the box (seed not used to build the table or set its bound): |C_table/C_layer - 1| against the table's bound, the layer bound 2 x estimate + 1e-4 against its tabulated value; the package table against the layer model recomputed at a seeded slice of its nodes (config layer.table.slice; the full rebuild is the target layer_tables), where Chebyshev interpolation is exact"
  tolerance: "reproduced if every held-out point is within both parts of the bound, the package table gives the rebuilt q at the slice's nodes to 5e-10 and its layer bound nodes to 2e-9 (the largest spreads measured over BLAS kernels, 4.0e-11 and 1.3e-10, times 10, rounded up)"
- id: layer-table-cost
  stage: layer
  set: table
  timing: true
  where: "not in the paper (library: the layer model at closed-form cost, for DEM codes)"
  statement: "the tabulated layer model evaluates at least 10^5 contacts per second on one core, so a DEM packing of 10^6 bonds gets its edge-aware springs in seconds"
  paper_value: "not in the paper"
  method: "the held-out points repeated to timed_contacts contacts, one vectorized call of the tabulated law with its bound, median of timed_repeats calls, per contact; the layer model with its estimate timed over the held-out points in the same run, giving the ratio of costs; single-threaded"
  tolerance: "reproduced if both problems reach 10^5 evaluations per second (a wall-clock measurement: the verdict may differ on another machine or under load)"
  criteria: {min_rate: 1.0e+5}
