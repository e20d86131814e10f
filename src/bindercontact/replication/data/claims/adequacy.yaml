- id: adequacy-E1-modulus
  origin: "printed paper (eq. (3) defines the wrong modulus for E1)"
  stage: adequacy
  where: "eq. (3) with eq. (6)"
  statement: "E1 in (6) is the particle's constraint modulus E1 = 2 G1 (1 - nu1)/(1 - 2 nu1)"
  paper_value: "E1 = 2 G1 (1 - nu1)/(1 - 2 nu1)"
  method: "FEM of a frictionless rigid punch on the particle against (1 - nu1^2)/(2 a E1) with E1 Young's modulus and with E1 the constrained modulus"
  tolerance: "a modulus fits if FEM matches its value within FEM's error estimate + 1e-4; erratum if only Young's fits"
  criteria: {fem_margin: 1.0e-4}
  explanation:
    erratum: "In (6), E1 must be Young's modulus, not the constraint modulus that (3) defines."
    reproduced: "The constraint modulus fits, Young's modulus does not."
    not reproduced: "Neither modulus fits within the tolerance."
    cannot be checked: "At this nu1 the two moduli coincide."
- id: adequacy-E2-modulus
  stage: adequacy
  where: "eq. (3) with eq. (5)"
  statement: "E2 in (5) is the binder's constraint modulus E2 = 2 G2 (1 - nu2)/(1 - 2 nu2)"
  paper_value: "E2 = 2 G2 (1 - nu2)/(1 - 2 nu2)"
  method: "FEM of the binder alone (rigid particle), C/C1z - 1 extrapolated to h0/a -> 0, with E2 = M2 and with E2 = Young's modulus"
  tolerance: "intercept with M2 within 1e-3 of 0, with Young's modulus within 1e-3 of Y2/M2 - 1, for every nu2"
  criteria: {max_intercept: 1.0e-3}
  explanation:
    reproduced: "With E2 = M2 the intercepts vanish, with E2 = Young's modulus they are Y2/M2 - 1 = (1 + nu2)(1 - 2 nu2)/(1 - nu2) - 1: E2 in (5) is the constrained modulus of (3), as the paper says."
    not reproduced: "The thin-layer limit does not single out the constrained modulus at the tolerance."
- id: adequacy-thin-layer-h0
  stage: adequacy
  where: "eq. (5) and the sentence before it"
  statement: "for a thin binder the normal strain is uniform across it: w2 = h p/E2"
  paper_value: "approximation for a thin layer (no range stated)"
  method: "FEM of the binder alone: C/C1z - 1 over h0/a per nu2, its limit and slope c(nu2) at h0/a -> 0"
  tolerance: "the error vanishes as h0/a -> 0 (as adequacy-E2-modulus) and grows monotonically with h0/a"
  criteria: {roundoff: 1.0e-9}
  explanation: "c(nu2) is the error the free edge adds, where (5)'s lateral constraint is released. With a deformable particle it is diluted by the binder's share C1z/(C1z + C2z). The limit h0/a -> 0 is judged as in adequacy-E2-modulus; monotone means no decrease beyond roundoff (nu2 = 0: zero to roundoff)."
- id: adequacy-nu2-through-E2
  stage: adequacy
  where: "eqs. (3), (5), (7)"
  statement: "the binder's Poisson ratio enters the normal compliance only through E2"
  paper_value: "nu2 appears only in E2 (3)"
  method: "sweep: spread over nu2 of the reduced model's (E2 = M2) relative error against FEM at fixed h0/a, E1/M2 and d"
  tolerance: "spread <= 1 %"
  criteria: {max_spread: 0.01}
- id: adequacy-normal-pressure-only
  stage: adequacy
  where: "eq. (6) and the sentence before it"
  statement: "the particle's displacement follows from Boussinesq's solution for the normal pressure p(r) alone"
  paper_value: "half-space premise 'justifiable'; interface shear not considered"
  method: "bonded over frictionless rigid punch (exact Mossakovskii/Boussinesq and FEM), and the reduced model's error against FEM at the stiffest binder and thinnest h0 of the sweep"
  tolerance: "the neglected interface shear changes the particle's compliance by <= 1 %"
  criteria: {max_effect: 0.01}
  explanation: "(6) loads the particle by normal pressure only; the bonded interface also carries shear, which for a rigid binder stiffens the particle by the factor given. How much of it a binder realises depends on its in-plane stiffness relative to the particle, M2 h0/(E1 a): where the error rises with it, the thinner (or softer) the binder, the more freely the particle's surface slips under it."
- id: adequacy-validity-1pct
  stage: adequacy
  where: "Formulation ('two large particles with a thin layer of binder')"
  statement: "the reduced model (7) represents the joint for a thin binder"
  paper_value: "no range stated"
  method: "sweep: reduced model (E2 = M2) against FEM, FEM's error estimate added; per nu2 the largest h0/a within 1 % at every E1/M2 and d"
  tolerance: "reproduced if every point of the sweep's thinnest binder is within 1 %"
  criteria: {tolerance: 0.01}
  explanation: "Reduced model (7) with E2 = M2 against FEM, FEM's error estimate added; a largest h0/a of 0 means not even the thinnest binder of the sweep."
- id: adequacy-validity-5pct
  stage: adequacy
  where: "Formulation ('two large particles with a thin layer of binder')"
  statement: "the reduced model (7) represents the joint for a thin binder"
  paper_value: "no range stated"
  method: "as adequacy-validity-1pct at 5 %"
  tolerance: "reproduced if every point of the sweep's thinnest binder is within 5 %"
  criteria: {tolerance: 0.05}
  explanation: "Reduced model (7) with E2 = M2 against FEM, FEM's error estimate added; a largest h0/a of 0 means not even the thinnest binder of the sweep."
- id: adequacy-closed-form
  stage: adequacy
  where: "eq. (42), Conclusions"
  statement: "the best estimate C1z + C2z is a good approximation for use as the particle interaction law"
  paper_value: "agrees favorably with the discretized exact solutions"
  method: "sweep: (42) with E2 = M2 against FEM, FEM's error estimate added"
  tolerance: "reproduced if (42) is within 5 % wherever the reduced model (7) is"
  criteria: {tolerance: 0.05}
  explanation: "The best estimate (42) with E2 = M2 against FEM, FEM's error estimate added."

- id: adequacy-tangential-traction-only
  stage: adequacy
  set: tangential
  where: "eqs. (10)-(14)"
  statement: "the particle's tangential displacement follows from Cerruti's solution for the interfacial tangential traction alone; the binder is in simple shear, u2 = h q/G2 (11)"
  paper_value: "premise (no interface moment, no tilt, no free edge)"
  method: "sweep over h0/a, nu2, G1/G2, d: the reduced vector model (full Cerruti tensor) against mode-1 FEM; its error's range, sign and trend with the lever arm h(a)/a"
  tolerance: "the reduced model within 1 % of FEM (FEM's error estimate added) at every point"
- id: adequacy-tangential-validity-1pct
  stage: adequacy
  set: tangential
  where: "Formulation ('two large particles with a thin layer of binder')"
  statement: "the reduced tangential model (10)-(14) represents the joint for a thin binder"
  paper_value: "no range stated"
  method: "sweep: reduced vector model against mode-1 FEM, FEM's error estimate added; per nu2 the largest h0/a within 1 % at every G1/G2 and d"
  tolerance: "reproduced if every point of the sweep's thinnest binder is within 1 %"
- id: adequacy-tangential-validity-5pct
  stage: adequacy
  set: tangential
  where: "Formulation ('two large particles with a thin layer of binder')"
  statement: "the reduced tangential model (10)-(14) represents the joint for a thin binder"
  paper_value: "no range stated"
  method: "as adequacy-tangential-validity-1pct at 5 %"
  tolerance: "reproduced if every point of the sweep's thinnest binder is within 5 %"
- id: adequacy-tangential-closed-form
  stage: adequacy
  set: tangential
  where: "eq. (43), Conclusions"
  statement: "the best estimate C1x + C2x is a good approximation for use as the particle interaction law"
  paper_value: "agrees favorably with the discretized exact solutions"
  method: "sweep: (43) against mode-1 FEM, FEM's error estimate added"
  tolerance: "reproduced if (43) is within 5 % wherever the reduced model is"

