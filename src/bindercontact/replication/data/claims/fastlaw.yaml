# Claims of the library, not of the paper: the fast laws offered beside the paper's
# closed forms (closed_form estimate="interpolated" and estimate="corrected").
- id: fastlaw-interpolated-accuracy
  stage: fastlaw
  where: "library: closed_form estimate='interpolated' (eq. (7) and the tangential vector model, tabulated)"
  statement: "the interpolated law equals the accurate solver to 1e-10 relative everywhere in the box E1/E2 (G1/G2) in [1e-6, 1e6], h0/a in [1e-3, 10], d in [0, 0.999], nu1 in [0, 0.499]"
  paper_value: "not in the paper (the paper offers C1 + C2, up to 5 % low)"
  method: "seeded random held-out points (not table nodes, other seeds than the table's own validation) in the box, a quarter on its faces, beyond the table's eps range at both ends and over the whole input domain; |C/C_ref - 1| against the accurate solver at a finer resolution than the table's nodes"
  tolerance: "max error <= 1e-10 at every point, normal and tangential"
- id: fastlaw-interpolated-bound
  stage: fastlaw
  where: "library: the interpolated law's stated error bound (bindercontact.fastlaw.interpolated, returned by *_with_bound)"
  statement: "every value of the interpolated law is within its stated relative error bound"
  paper_value: "not in the paper"
  method: "the same held-out points: count of errors above the table file's error_bound, with the reference's own error estimate beside it"
  tolerance: "no point above the bound (a point above it is a defect of the bound)"
  # max error/bound of an error at the level of rounding (1e-15): moved by 2.8e-2 between BLAS kernels
  reproducible_atol: 0.3
- id: fastlaw-corrected-accuracy
  stage: fastlaw
  where: "library: closed_form estimate='corrected' (C1 + C2 times a five-coefficient correction)"
  statement: "the corrected closed form is within 0.3 % of the accurate solver over the same box, exact in both limits"
  paper_value: "not in the paper (C1 + C2, eqs. (42), (43), is up to 5 % low)"
  method: "the same held-out points: |C/C_ref - 1| against the accurate solver"
  tolerance: "max error <= 3e-3, normal and tangential"
- id: fastlaw-corrected-bound
  stage: fastlaw
  where: "library: the corrected form's stated error bound (bindercontact.fastlaw.corrected)"
  statement: "every value of the corrected closed form is within its stated relative error bound"
  paper_value: "not in the paper"
  method: "the same held-out points: count of errors above the stated bound of corrected.json"
  tolerance: "no point above the bound"
- id: fastlaw-table-reproducible
  stage: fastlaw
  where: "library: the package data data/tables (tables and corrected coefficients)"
  statement: "the committed tables and coefficients are what the solvers give with the settings they record"
  paper_value: "not in the paper"
  method: "a slice of the tables (pieces listed in the config) rebuilt from the solvers and compared coefficient by coefficient; the corrected forms listed refitted to fresh solver samples; the settings recorded in the files compared with the config"
  tolerance: "every rebuilt coefficient within 1e-14 of the package's (the largest spread measured over BLAS kernels, 3.4e-16, times 10, rounded up), the refits give the package's digits, the recorded settings equal the config's"
- id: fastlaw-throughput
  stage: fastlaw
  set: cost
  timing: true
  where: "library: the fast laws, vectorized over numpy arrays"
  statement: "the interpolated law and the corrected closed form evaluate 10^6 contacts per second or more on one core"
  paper_value: "not in the paper"
  method: "10^6 random contacts in the box, one vectorized call per method, median wall time of repeats divided by the contacts, single-threaded; the accurate solvers timed per point on a subset in the same run, giving the ratio of costs"
  tolerance: "every fast law >= 10^6 evaluations per second (a wall-clock measurement: the verdict may differ on another machine or under load)"
