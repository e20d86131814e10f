"""The paper's reduced model: the binder as a bed of springs on two half-spaces.

Eq. (7) for the normal load (:mod:`.normal`, its Appendix A operators in
:mod:`.operators`), the vector model (10)-(14) for the tangential load
(:mod:`.tangential`), and both on the sphere gap of two grains (:mod:`.spheres`).
Compliances per half-joint, m/N; the binder's constrained modulus E2 = M2 for the
normal load and its shear modulus G2 for the tangential one (see
:mod:`bindercontact.conventions`).

The family's face:

* :func:`normal_compliance`, :func:`normal_compliance_with_error` (eq. (7) on the
  paper's profile);
* :func:`tangential_compliance` (the vector model; its self-check is
  :func:`bindercontact.reduced.tangential.solve`'s diagnostics);
* the sphere-gap twins ``sphere_normal_compliance[_with_error]`` and
  ``sphere_tangential_compliance[_with_error]``.
"""

from bindercontact.reduced.normal import compliance as normal_compliance
from bindercontact.reduced.normal import compliance_with_error as normal_compliance_with_error
from bindercontact.reduced.spheres import normal_compliance as sphere_normal_compliance
from bindercontact.reduced.spheres import normal_compliance_with_error as sphere_normal_compliance_with_error
from bindercontact.reduced.spheres import tangential_compliance as sphere_tangential_compliance
from bindercontact.reduced.spheres import tangential_compliance_with_error as sphere_tangential_compliance_with_error
from bindercontact.reduced.tangential import compliance as tangential_compliance

__all__ = ["normal_compliance", "normal_compliance_with_error", "sphere_normal_compliance",
           "sphere_normal_compliance_with_error", "sphere_tangential_compliance",
           "sphere_tangential_compliance_with_error", "tangential_compliance"]
