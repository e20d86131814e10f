# The rotation stage: the joint's twisting (rotation about its axis). The paper gives no
# twisting law; these claims are the library's: the torsion FEM (bindercontact.fem.torsion)
# against its exact limits and for convergence, and the closed-form twisting law
# C1t + C2t (bindercontact.closed_form.twisting_compliance) against the FEM.
- id: twist-fem-reissner-sagoci
  stage: rotation
  where: "not in the paper (library: fem.torsion, the joint's twisting stiffness; the stiff-binder limit)"
  statement: "with a binder much stiffer than the particle the FEM's twisting compliance tends to Reissner-Sagoci's bonded rigid disc, 3/(16 G1 a^3), plus the layer's 2 h0/(pi G2 a^4)"
  paper_value: "not in the paper"
  method: "torsion FEM (default grading, two-mesh estimate) at G2/G1 = 1e6, d = 0, h0/a = 0.1 (rotation.twisting.stiff_binder) against 3/(16 G1 a^3) + 2 h0/(pi G2 a^4 Y(d))"
  tolerance: "reproduced if |FEM/limit - 1| <= 2 x the FEM's own two-mesh error estimate"
  criteria: {estimate_factor: 2.0}
  explanation: "The particle's far field turns rigidly by phi, the binder's mid-plane not at all; with G2 >> G1 the binder is a rigid disc bonded to the particle, whose torque is Reissner-Sagoci's T = 16 G1 a^3 phi/3, and the layer adds its simple shear, exact at d = 0. The discrete joint is stiffer than the exact one, so the FEM approaches from below."
- id: twist-fem-thin-layer
  stage: rotation
  where: "not in the paper (library: fem.torsion and closed_form.binder_compliance_twisting, the joint's twisting stiffness; the rigid-particle limit)"
  statement: "with a rigid particle the FEM equals the twisted layer's 2 h0/(pi G2 a^4) for a flat layer (d = 0), and for a curved layer the closed form C1t = 2 h0/(pi G2 a^4 Y(d)) is off by an error vanishing as (h0/a)^2"
  paper_value: "not in the paper"
  method: "torsion FEM with G1 = inf (the binder alone) at the h0/a of rotation.twisting.rigid_particle, at d = 0 and at its d > 0; the observed order ln(e2/e1)/ln(h2/h1) of e = C1t/FEM - 1 between successive h0/a"
  tolerance: "reproduced if |FEM/C1t - 1| <= 1e-10 at d = 0 and every observed order at d > 0 lies in [1.8, 2.2]"
  criteria: {flat_max_dev: 1.0e-10, min_order: 1.8, max_order: 2.2}
  explanation: "At d = 0 the layer's simple shear u = phi r z/h0 has tau_rtheta = 0, so its free edge is traction-free: it is the exact field, and quadratic elements contain it. For d > 0, C1t neglects tau_rtheta = G2 (du/dr - u/r), which the layer's slope d h/dr = 2 d h0 r/a^2 brings in; its share of the energy is of order (h0/a)^2."
- id: twist-fem-convergence
  stage: rotation
  where: "not in the paper (library: fem.torsion, the joint's twisting stiffness; the mesh convergence)"
  statement: "the torsion FEM converges as the mesh is refined: the compliance rises towards its limit (the discrete joint is stiffer) and its change per refinement falls at least twofold"
  paper_value: "not in the paper"
  method: "one joint (rotation.twisting.convergence: G1 = G2, h0/a = 0.1, d = 0.5) at three mesh gradings; changes of the compliance from each grading to the next finer, and the ratio of successive changes"
  tolerance: "reproduced if every change is positive (approach from below) and every ratio of successive changes is >= 2"
  criteria: {min_ratio: 2.0}
  explanation: "Quadratic elements converge in energy at twice their rate in displacement: a grading step of sqrt(2) would divide the compliance's error by up to four. A ratio near 2 to 4 is that rate on a graded mesh; the two-mesh estimate at each grading is listed beside it."
- id: twist-closed-form-1pct
  stage: rotation
  where: "not in the paper (library: closed_form.twisting_compliance, the joint's twisting stiffness)"
  statement: "the closed-form twisting law C1t + C2t = 2 h0/(pi G2 a^4 Y(d)) + 3/(16 G1 a^3) is within 1 % of full elasticity over h0/a in [0.01, 0.25], d in [0, 0.9], G1/G2 in [0.01, 100]"
  paper_value: "not in the paper"
  method: "the box's grid (rotation.twisting: h0_over_a, d, stiffness_ratio): C1t + C2t against the torsion FEM, the FEM's two-mesh estimate added"
  tolerance: "reproduced if |(C1t + C2t)/FEM - 1| + FEM's estimate <= 1 % at every joint of the grid"
  criteria: {tolerance: 0.01}
  explanation:
    reproduced: "The closed form is within 1 % of the FEM at every joint of the grid."
    not reproduced: "A result, not a failure of the check. In series, each part is taken as loaded by the other as if that were rigid (the layer twisted between rigid faces, the particle by a rigid disc): exact in both limits of the flat layer, it leaves out their interaction in between, and C1t a curved layer's tau_rtheta. The detail gives the measured range, the largest error and the joint where it occurs."
- id: twist-closed-form-5pct
  stage: rotation
  where: "not in the paper (library: closed_form.twisting_compliance, the joint's twisting stiffness)"
  statement: "the closed-form twisting law C1t + C2t = 2 h0/(pi G2 a^4 Y(d)) + 3/(16 G1 a^3) is within 5 % of full elasticity over h0/a in [0.01, 0.25], d in [0, 0.9], G1/G2 in [0.01, 100]"
  paper_value: "not in the paper"
  method: "as twist-closed-form-1pct at 5 %"
  tolerance: "reproduced if |(C1t + C2t)/FEM - 1| + FEM's estimate <= 5 % at every joint of the grid"
  criteria: {tolerance: 0.05}
  explanation:
    reproduced: "The closed form is within 5 % of the FEM at every joint of the grid."
    not reproduced: "A result, not a failure of the check. In series, each part is taken as loaded by the other as if that were rigid (the layer twisted between rigid faces, the particle by a rigid disc): exact in both limits of the flat layer, it leaves out their interaction in between, and C1t a curved layer's tau_rtheta. The detail gives the measured range, the largest error and the joint where it occurs."
