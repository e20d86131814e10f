- id: dem-closed-form-5pct
  stage: dem
  where: "Introduction and Conclusions (the compliances as a contact law for discrete-element models)"
  statement: "the closed-form best estimates (42)-(43) serve as a particle-binder contact law for a DEM model of a bonded granular material"
  paper_value: "no accuracy stated for a packing"
  method: "A bonded periodic packing (made by YADE), its relaxed stiffness by the exact static solve of the bonded network (bindercontact.dem.network: every sphere in force and moment equilibrium), effective Young's modulus from the normal block of that stiffness with every bridge's kn, ks from (42)-(43) against the same with the edge-aware binder model (normal and tangential), the reference; YADE's own loading of the reference law checks the solve (dem-exact-yade). The scene's bridge rule keeps every bridge inside the box where that model was validated against FEM (h0/a <= 0.25, d <= 0.9); the count of bridges outside it is part of the measurement"
  tolerance: "reproduced if the effective Young's modulus is within 5 % of the reference law's"
  criteria: {tolerance: 0.05}
  explanation: "The packing's modulus averages the bridges' stiffnesses; the closed form's error per bridge (up to ~6 % low in compliance at large d and thick binder) carries into it, weighted by each bridge's share of the load."
- id: dem-closed-form-1pct
  stage: dem
  where: "Introduction and Conclusions (the compliances as a contact law for discrete-element models)"
  statement: "the closed-form best estimates (42)-(43) serve as a particle-binder contact law for a DEM model of a bonded granular material"
  paper_value: "no accuracy stated for a packing"
  method: "as dem-closed-form-5pct"
  tolerance: "reproduced if the effective Young's modulus is within 1 % of the reference law's"
  criteria: {tolerance: 0.01}
- id: dem-law-cost
  stage: dem
  where: "Conclusions (closed forms 'convenient' for numerical models)"
  statement: "a closed-form contact law costs little beside the DEM computation"
  paper_value: "not quantified"
  method: "wall time to compute every bridge's kn, ks by each law against YADE's run time of the three uniaxial-strain loadings of the reference law (relaxed to the stage's unbalanced-force threshold)"
  tolerance: "reproduced if the exact reduced law (interpolated) takes at most 1 % of YADE's run time"
  timing: true
  criteria: {max_ratio: 0.01}
- id: dem-exact-yade
  stage: dem
  where: "The DEM stage's method (not a claim of the paper): the per-law moduli come from the exact static solve, YADE cross-checks it"
  statement: "YADE's quasi-static relaxation and the exact static equilibrium of the bonded network give the same stiffness"
  paper_value: "not in the paper"
  method: "the reference law's bonded packing loaded in YADE in uniaxial strain along each axis (strain ramped, then held under local damping until the unbalanced force is below the stage's threshold), its normal stiffness diagonal D_ll = sigma_ll/eps_l against the relaxed stiffness of the same network from bindercontact.dem.network.effective_stiffness (YADE's contact point and lever arms R - delta/2, free rotations, periodic minimum image, Love-Weber stress; conjugate gradients to the stage's tolerance)"
  tolerance: "reproduced if every diagonal entry agrees to 1e-3 (relative)"
  criteria: {tolerance: 1.0e-3}
  explanation: "The bonds are linear and never break, so the network has one static equilibrium; YADE's state approaches it as the unbalanced force falls (measured on the 2000-sphere scene: -0.05 to -0.28 % at 1e-4, within 0.04 % at 1e-5, 0.03 % at 1e-6; what remains is of the order of the imposed strain, the second-order terms of YADE's finite strain)."
- id: dem-cement-dvorkin-5pct
  stage: dem
  set: cement
  where: "Dvorkin, Nur & Yin (1994), Dvorkin & Nur (1996): the contact-cement stiffness factors Sn, St (not a claim of the paper)"
  statement: "Dvorkin's fitted stiffness factors serve as the contact law of cemented touching grains in a DEM model"
  paper_value: "the fit's accuracy in a packing is not stated"
  method: "The packing of the first scene with its grains touching (radii scaled so the closest pair touches, every pair closer than the contact threshold a contact, treated as h0 = 0), calcite-like cement at each contact out to the radius that holds the cement volume per contact, its relaxed stiffness by the exact static solve exactly as the first scene (YADE's loading of the reference law checks it, dem-cement-exact-yade); every bond's kn, ks from Dvorkin's fitted Sn, St (open_petro_elastic) against the same with the exact reduced model for touching grains (the sphere-gap solver, error estimate held to 1e-8), the reference"
  tolerance: "reproduced if the packing's effective Young's modulus and Poisson ratio are both within 5 % of the reference law's"
  criteria: {tolerance: 0.05}
  explanation: "The packing averages the bonds' stiffnesses; the fit's error per bond at this (Λ, alpha) carries into the moduli, the shear factor's error into the Poisson ratio."
- id: dem-cement-dvorkin-1pct
  stage: dem
  set: cement
  where: "Dvorkin, Nur & Yin (1994), Dvorkin & Nur (1996): the contact-cement stiffness factors Sn, St (not a claim of the paper)"
  statement: "Dvorkin's fitted stiffness factors serve as the contact law of cemented touching grains in a DEM model"
  paper_value: "the fit's accuracy in a packing is not stated"
  method: "as dem-cement-dvorkin-5pct"
  tolerance: "reproduced if the packing's effective Young's modulus and Poisson ratio are both within 1 % of the reference law's"
  criteria: {tolerance: 0.01}
- id: dem-cement-closed-form
  stage: dem
  set: cement
  where: "Closed forms (42)-(43), with the binder term over the grains' actual gap, at h0 = 0"
  statement: "the closed-form compliance C1 + C2 serves as the contact law of cemented touching grains in a DEM model"
  paper_value: "the paper's closed forms assume a film (h0 > 0)"
  method: "as dem-cement-dvorkin-5pct, every bond's kn, ks from C1 + C2 with C1 integrated over the sphere gap (zero at h0 = 0, so C = C2: the rigid bond)"
  tolerance: "reproduced if the packing's effective Young's modulus is within 5 % of the reference law's"
  criteria: {tolerance: 0.05}
  explanation: "At h0 = 0 the binder term vanishes and C1 + C2 is the rigid bond, the stiffest the model allows: the packing is too stiff by the cement's share of each bond's compliance."
- id: dem-cement-effective-medium
  stage: dem
  set: cement
  where: "Dvorkin's contact-cement model (Rock Physics Handbook, §5.4): K_dry, G_dry of a random pack of identical cemented grains"
  statement: "the contact-cement effective medium gives the dry moduli of a cemented grain pack"
  paper_value: "K = C_n (1 - phi) M_c Sn/6, G = 3K/5 + 3 C_n (1 - phi) G_c St/20"
  method: "Dvorkin's K_dry, G_dry (uniform strain over the pack, bindercontact.grains.dvorkin.pack_moduli) with the DEM packing's own coordination number and porosity, the mean radius and the contact of Dvorkin's law's mean kn, ks, against the DEM packing's K and G (from its E and nu) with the same contact law"
  tolerance: "reproduced if both K and G are within 10 % of the DEM packing's"
  criteria: {tolerance: 0.1}
  explanation: "The effective medium assumes every grain moves with the mean strain; in the DEM packing the grains relax (non-affine motion), which lowers the moduli most in shear and most at low coordination."
- id: dem-cement-exact-yade
  stage: dem
  set: cement
  where: "The DEM stage's method (not a claim of the paper): the per-law moduli come from the exact static solve, YADE cross-checks it"
  statement: "YADE's quasi-static relaxation and the exact static equilibrium of the bonded network give the same stiffness"
  paper_value: "not in the paper"
  method: "as dem-exact-yade, on the cemented scene with the reference law grain"
  tolerance: "reproduced if every diagonal entry agrees to 1e-3 (relative)"
  criteria: {tolerance: 1.0e-3}
