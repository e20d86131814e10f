# The law stage: the contact law that chooses its model. Two claims sets: "envelope"
# (the modelling-error envelopes of the reduced models) and the main set (the law on
# the layer stage's held-out FEM points and its model-choice map).
- id: envelope-normal
  stage: law
  set: envelope
  where: "eq. (7)"
  statement: "the envelope bounds the reduced normal model's modelling error against full elasticity over the layer model's box"
  paper_value: "not in the paper"
  method: "random points of the box (seed not used to build it): |C_reduced/C_layer - 1| + layer bound; held-out FEM points: |C_reduced/C_fem - 1| + FEM's estimate; both against the package envelope; package data against the rebuild"
  tolerance: "reproduced if no point exceeds the envelope and every package value equals the rebuild's to 6e-10 absolute (the largest spread measured over BLAS kernels, 5.5e-11, times 10, rounded up)"
- id: layer-bound-normal
  stage: law
  set: envelope
  where: "not in the paper"
  statement: "the normal layer model's bound 2 x estimate + 1e-4 covers its error against FEM"
  paper_value: "not in the paper"
  method: "held-out FEM points of the layer validation set: |C_layer/C_fem - 1| against the bound"
  tolerance: "reproduced if the bound covers every held-out point"
- id: envelope-tangential
  stage: law
  set: envelope
  where: "eqs. (10)-(14)"
  statement: "the envelope bounds the reduced tangential model's modelling error against full elasticity over the layer model's box"
  paper_value: "not in the paper"
  method: "random points of the box (seed not used to build it): |C_reduced/C_layer - 1| + layer bound; held-out FEM points: |C_reduced/C_fem - 1| + FEM's estimate; both against the package envelope; package data against the rebuild"
  tolerance: "reproduced if no point exceeds the envelope and every package value equals the rebuild's to 6e-10 absolute (the largest spread measured over BLAS kernels, 5.5e-11, times 10, rounded up)"
- id: layer-bound-tangential
  stage: law
  set: envelope
  where: "not in the paper"
  statement: "the tangential layer model's bound 2 x estimate + 1e-4 covers its error against FEM"
  paper_value: "not in the paper"
  method: "held-out FEM points of the layer validation set: |C_layer/C_fem - 1| against the bound"
  tolerance: "reproduced if the bound covers every held-out point"
- id: law-rtol-1pct
  stage: law
  where: "not in the paper"
  statement: "the contact law with rtol = 0.01 returns values within 1 % of full elasticity"
  paper_value: "not in the paper"
  method: "the layer validation sets' held-out FEM points, normal and tangential: |C/C_fem - 1| + FEM's estimate"
  tolerance: "reproduced if every point is within 1 %"
- id: law-rtol-5pct
  stage: law
  where: "not in the paper"
  statement: "with rtol = 0.05 the contact law serves thin-binder scenes (h0/a <= 0.25) without calling FEM"
  paper_value: "not in the paper"
  method: "the held-out FEM points and the model-choice map's grid: models served at rtol = 0.05; error against FEM at the held-out points"
  tolerance: "reproduced if FEM serves no element and every held-out point is within 5 %"
  timing: true
