# How the replication report presents the claims: the headline findings it opens
# with, and for each claim the one number a reader looks at first ("headline": a key
# of the claim's measured value; "percent": shown in %). No number is written here:
# every number the report shows comes from the judged claims files.
findings:
  - title: "(A3) lacks a square root"
    text: >
      As transcribed, the kernel approximation of Appendix A tends to twice the exact
      ring integral as k -> 1 and the lower bound of (A1) fails. With the square root
      restored in J1 every stated property of (A1)-(A4) holds, and I_a is a good
      approximation of I.
    claims: [A1-bounds, A4-endpoints, FigA1-approximation]
  - title: "H(d) in closed form; the paper's fit (30) lies above it"
    text: >
      H(0) is 2 + 4G (G Catalan's constant). The paper's constant term and its fit lie
      above the defining integral everywhere on [0, 0.99], so the upper bound (31)
      stays an upper bound.
    claims: [eq30-H0, eq30-fit-accuracy, eq30-upper-direction]
  - title: "The bounds: b1 about 1.2 and b2 about 0.8 hold; the gap is wider than stated"
    text: >
      b1 and b2 have the extreme values the paper states, but the largest gap between
      the bounds, relative to the best estimate, is above the stated 18 to 20 %.
    claims: [Fig2-b1-extreme, Fig2-b2-extreme, bound-gap-18-20]
  - title: "Fig. 4 does not reproduce as \"almost indiscernible\""
    text: >
      Against an error-controlled solution of the governing equation (7), the best
      estimate C1 + C2 is always low, by several percent near E1/E2 = 2, for the normal
      and for the tangential compliance. The bounds and orderings hold everywhere tested.
    claims: [Fig4-agreement, Fig4-tangential-agreement, eq31-upper-bound, eq39-lower-bound,
             eq35-upper-bound, eq41-lower-bound]
  - title: "Appendix A as printed is inconsistent; in its intent it carries a bias"
    text: >
      The printed discretisation (A9)-(A12) has slips in its weights, its Delta and its
      indices; read in its evident intent, with I_a, it converges to a value off the
      exact solution by the kernel approximation's bias.
    claims: [A9-rho-factor, A10-delta, A11-index, A12-end-weight, FigA-numerics-exact]
  - title: "The tangential derivation has four slips; eq. (12)'s neglected coupling is of order nu1^2"
    text: >
      (29) lacks 1/h(r), (33) has a spurious 2 pi, (34)'s coefficient should be 4/pi^2
      and (37) ends in C2x P_z for C2x P_x. The scalar eq. (12) differs from the full
      Cerruti vector model by a term of order nu1^2, as stated.
    claims: [eq29-missing-weight, eq33-two-pi, eq34-coefficient, eq37-Pz, eq12-nu-squared]
  - title: "Which moduli, and where the reduced model holds"
    text: >
      E1 must be the particle's Young's modulus (not the constrained modulus of (3)),
      E2 the binder's constrained modulus. Against full axisymmetric elasticity (FEM),
      the reduced model (7) is within 5 % only for thin binders, the thinner the larger
      the binder's Poisson ratio, and within 1 % nowhere on the sweep.
    claims: [adequacy-E1-modulus, adequacy-E2-modulus, adequacy-validity-5pct, adequacy-validity-1pct]
  - title: "The tangential reduced model is too stiff: the interface moment and tilt it leaves out"
    text: >
      Against mode-1 axisymmetric elasticity (FEM), the reduced tangential model
      (10)-(14) gives too low a compliance at every point of the sweep, the more so the
      higher the binder's edge h(a) at which the tangential force reaches the particle:
      the interface carries a moment and the particle tilts, which the model leaves out.
    claims: [adequacy-tangential-traction-only, adequacy-tangential-validity-5pct,
             adequacy-tangential-validity-1pct, adequacy-tangential-closed-form]
  - title: "A binder model with its free edge reaches full elasticity at integral-equation cost"
    text: >
      Expanding the binder's displacement through its thickness and coupling it both ways
      to the exact half-space (normal and shear, with the cross terms) captures the
      bulging at the free edge and the interface shear that eq. (7) leaves out, and in
      the first azimuthal mode the interface moment and tilt that (10)-(14) leave out. On
      held-out points drawn at random over the box it stays within the target of FEM,
      with no fitted constant, and its error band covers every point.
    claims: [layer-normal-target, layer-normal-band, layer-normal-modes, layer-tangential-target,
             layer-tangential-band]
  - title: "A contact law that serves the cheapest model meeting a tolerance"
    text: >
      A modelling-error envelope of the reduced models, tabulated over (h0/a, nu2,
      stiffness ratio) from the edge-aware model and never exceeded at random or held-out
      FEM points, lets closed-form-cost models serve where their bound allows; elsewhere
      the edge-aware model serves, tabulated as a correction of the reduced model at
      closed-form cost (within its stated bound of the edge-aware model at every held-out
      point) or solved, and FEM only outside its validated box. At 1 % the law
      stays within 1 % of FEM on the held-out points; at 5 % it serves thin binders
      (h0/a up to 0.25) without calling FEM.
    claims: [envelope-normal, envelope-tangential, layer-bound-normal, layer-bound-tangential,
             layer-table-normal, layer-table-tangential, layer-table-cost, law-rtol-1pct, law-rtol-5pct]
  - title: "The reduced model at closed-form cost, for discrete-element codes"
    text: >
      In its dimensionless variables the exact law is a smooth function of two (normal)
      or three (tangential) variables with known limits. Tabulated piecewise in Chebyshev
      polynomials it gives the solver's answer, within its stated bound at every held-out
      point, at the cost of a closed form; a correction of C1 + C2 with a handful of
      fitted coefficients in the compliance fraction, exact in both limits, closes most of
      the paper's gap as a formula to copy. The tables and coefficients are rebuilt from
      the solvers by the pipeline and match the package data.
    claims: [fastlaw-interpolated-accuracy, fastlaw-interpolated-bound, fastlaw-corrected-accuracy,
             fastlaw-throughput, fastlaw-table-reproducible]
  - title: "Touching grains: Dvorkin's contact-cement fits hold only for moderately stiff cement"
    text: >
      The paper's model extends to touching grains (h0 = 0), which is Dvorkin's contact-cement
      model; the pressure stays bounded at the axis and the compliance joins the film solution
      continuously. Against this exact solution the fitted Sn and St of rockphypy and
      open_petro_elastic (the same code) are within 5 % only in a band of moderately stiff
      cement, and exceed the rigid-bond bound for soft cement at small alpha and for stiff cement. The
      closed forms' binder term falls like 1/ln(1 + d) and misses the binder share of touching grains.
    claims: [dvorkin-Sn-accuracy, dvorkin-St-accuracy, dvorkin-rigid-bond-bound, dvorkin-conversion,
             touching-binder-term-vanishes, spheres-convergence]
  - title: "The twist: the torsion FEM meets its exact limits; binder and particle in series miss 5 %"
    text: >
      The paper gives no twisting law. A torsion FEM of the joint meets Reissner-Sagoci's
      bonded disc under a stiff binder and the twisted layer on a rigid particle (a flat
      layer exactly, a curved one with the closed form's error falling as (h0/a)^2), and
      converges from below. Against it, the twisting law built as the paper builds (42)
      and (43), binder and particle in series, is not within 5 % over the box of thin
      binders: it leaves out their interaction, which matters most where the two take
      comparable shares of the compliance, and more for thick, curved layers.
    claims: [twist-fem-reissner-sagoci, twist-fem-thin-layer, twist-fem-convergence, twist-closed-form-5pct,
             twist-closed-form-1pct]
  - title: "In a DEM packing the choice of law shows in the effective modulus"
    text: >
      A bonded periodic packing made in YADE, its stiffness from the exact static
      equilibrium of the bonded network (which YADE's own relaxation of the reference law
      matches to 1e-3), with every bridge's kn and ks from one law at a time, every bridge
      inside the box where the edge-aware law was validated
      against FEM: the paper's closed form (42)-(43) gives a stiffer packing than the
      edge-aware law, the reduced model (exact or corrected) less so, and neither meets
      5 %; the edge-aware law tabulated over its box (layer_interpolated) is the cheapest
      law within 1 %, at a small fraction of YADE's own run time, where the edge-aware
      law itself costs about as much as YADE's run.
    claims: [dem-closed-form-5pct, dem-closed-form-1pct, dem-law-cost, dem-exact-yade]
  - title: "Cemented sand in DEM: Dvorkin's fit as a contact law, and his effective medium"
    text: >
      The same packing with its grains touching and cement at each contact (Dvorkin's
      geometry): against the exact reduced model for touching grains, Dvorkin's fitted
      factors give the packing's moduli within a few percent at this cement and grain, at a
      small fraction of the solver's cost; the closed form at h0 = 0 is the rigid bond and
      too stiff. Dvorkin's effective medium, a uniform strain over a pack of identical
      grains, is much stiffer than the relaxed packing, most in shear.
    claims: [dem-cement-dvorkin-5pct, dem-cement-dvorkin-1pct, dem-cement-closed-form,
             dem-cement-effective-medium, dem-cement-exact-yade]
headlines:
  A1-bounds: {headline: transcribed_min_lower_gap}
  A4-endpoints: {headline: "transcribed at 1-k="}
  FigA1-approximation: {percent: true}
  eq30-fit-accuracy: {percent: true}
  eq30-upper-direction: {percent: true}
  Fig2-b1-extreme: {headline: "max b1 (integral H)"}
  Fig2-b2-extreme: {headline: "max b2"}
  bound-gap-18-20: {headline: "(U-L)/(C1+C2)", percent: true}
  Fig4-agreement: {headline: "max |best/C - 1|", percent: true}
  Fig4-tangential-agreement: {headline: "vector > max |best/C - 1|", percent: true}
  eq31-upper-bound: {headline: integral}
  eq44-best-between-bounds: {headline: "min (best - lower)/best"}
  eq45-best-between-bounds: {headline: "min (best - lower)/best"}
  eq41-lower-bound: {headline: vector}
  eq35-upper-bound: {headline: "vector, H integral"}
  A9-rho-factor: {percent: true}
  A10-delta: {percent: true}
  A11-index: {percent: true}
  A12-end-weight: {headline: "N=40", percent: true}
  FigA-numerics-exact: {headline: "max |C_paper/C - 1| (sweep)", percent: true}
  eq29-missing-weight: {headline: "(28) with (29) as printed", percent: true}
  eq33-two-pi: {headline: "printed factor"}
  eq34-coefficient: {headline: "C2x term of Chebyshev on (34) as printed / that of (35)"}
  eq37-Pz: {headline: "(37) as printed, P_z = 0", percent: true}
  eq12-nu-squared: {headline: "exponent min"}
  eq17-rigid-particle-limit: {headline: "rate C"}
  eq22-rigid-binder-limit: {headline: "rate C"}
  eq18-rigid-particle-limit: {headline: "rate dev_C_rigid_particle"}
  eq23-rigid-binder-limit: {headline: "rate dev_C_rigid_binder"}
  eq25-mindlin-exact: {headline: "max |U0/C2x - 1|"}
  adequacy-E1-modulus: {headline: "FEM/(E1 constrained) - 1", percent: true}
  adequacy-closed-form: {headline: "max |error| where (7) is within 5 %", percent: true}
  adequacy-validity-5pct: {headline: "largest h0/a within 5 %"}
  adequacy-validity-1pct: {headline: "largest h0/a within 1 %"}
  adequacy-nu2-through-E2: {headline: "max spread over nu2", percent: true}
  adequacy-thin-layer-h0: {headline: "c(nu2)"}
  adequacy-normal-pressure-only: {headline: "bonded/frictionless stiffness, exact"}
  adequacy-tangential-traction-only: {headline: "min rel error", percent: true}
  adequacy-tangential-validity-5pct: {headline: "largest h0/a within 5 %"}
  adequacy-tangential-validity-1pct: {headline: "largest h0/a within 1 %"}
  adequacy-tangential-closed-form: {headline: "max |error| where the reduced model is within 5 %", percent: true}
  layer-normal-target: {headline: "max |error|", percent: true}
  layer-normal-band: {headline: "max |error|/band"}
  layer-normal-modes: {headline: "max |error| by modes"}
  layer-tangential-target: {headline: "max |error|", percent: true}
  layer-tangential-band: {headline: "max |error|/band"}
  layer-tangential-modes: {headline: "max |error| by modes"}
  envelope-normal: {headline: "max error/envelope, FEM"}
  envelope-tangential: {headline: "max error/envelope, FEM"}
  layer-bound-normal: {headline: "max error/bound"}
  layer-bound-tangential: {headline: "max error/bound"}
  layer-table-normal: {headline: "max |C_table/C_layer - 1|", percent: true}
  layer-table-tangential: {headline: "max |C_table/C_layer - 1|", percent: true}
  layer-table-cost: {headline: "min evaluations/s"}
  law-rtol-1pct: {headline: "max |C/C_fem - 1| + FEM estimate", percent: true}
  law-rtol-5pct: {headline: "FEM calls"}
  fastlaw-interpolated-accuracy: {headline: "max |C/C_ref - 1|"}
  fastlaw-interpolated-bound: {headline: "points over the bound"}
  fastlaw-corrected-accuracy: {headline: "max |C/C_ref - 1|", percent: true}
  fastlaw-corrected-bound: {headline: "points over the bound"}
  fastlaw-table-reproducible: {headline: "max |coefficient difference|"}
  fastlaw-throughput: {headline: "min evaluations/s"}
  dvorkin-conversion: {headline: "contact cement, max rel. diff"}
  dvorkin-same-model: {headline: "max |fit/exact - 1| on that band", percent: true}
  dvorkin-Sn-accuracy: {headline: "max |fit/exact - 1|", percent: true}
  dvorkin-St-accuracy: {headline: "max |fit/exact - 1|", percent: true}
  dvorkin-rigid-bond-bound: {headline: "max Sn fit/rigid bond"}
  dvorkin-libraries: {headline: "max |rockphypy/open_petro - 1| Sn"}
  dvorkin-scenes: {headline: "clay > max |G_lib/G_exact - 1|", percent: true}
  touching-connects: {headline: "max |parabolic gap/eq. (7) - 1| (d < 1)"}
  touching-closed-form-log-decay: {headline: "max |C1 2 pi R E2 ln(1 + d) - 1|"}
  touching-binder-term-vanishes: {headline: "(C_touch - C2)/C2 > normal, clay", percent: true}
  touching-dvorkin-value: {headline: "worst |C_fit/C_exact - 1|", percent: true}
  spheres-eq7-equivalence: {headline: normal}
  spheres-film-continuity: {headline: "exponent of C(h0)/C(0) - 1 in h0"}
  spheres-second-method: {headline: normal}
  spheres-convergence: {headline: "max |default/reference - 1|"}
  spheres-limits: {headline: "rate of C/C2 - 1 in M1/M2"}
  spheres-axis-layer: {headline: "q(0)/lam"}
  dem-closed-form-5pct: {headline: "E_best/E_ref - 1", percent: true}
  dem-closed-form-1pct: {headline: "E_best/E_ref - 1", percent: true}
  dem-law-cost: {headline: "law time / YADE time > interpolated", percent: true}
  dem-cement-dvorkin-5pct: {headline: "E_dvorkin/E_ref - 1", percent: true}
  dem-cement-dvorkin-1pct: {headline: "nu_dvorkin/nu_ref - 1", percent: true}
  dem-cement-closed-form: {headline: "E_closed_form/E_ref - 1", percent: true}
  dem-cement-effective-medium: {headline: "G_dry/G_DEM - 1", percent: true}
  dem-exact-yade: {headline: "max |D_exact/D_YADE - 1| (diagonal)", percent: true}
  dem-cement-exact-yade: {headline: "max |D_exact/D_YADE - 1| (diagonal)", percent: true}
  twist-fem-reissner-sagoci: {headline: "FEM/limit - 1"}
  twist-fem-thin-layer: {headline: "observed order"}
  twist-fem-convergence: {headline: "ratio of successive changes"}
  twist-closed-form-1pct: {headline: "max |error|", percent: true}
  twist-closed-form-5pct: {headline: "max |error|", percent: true}
