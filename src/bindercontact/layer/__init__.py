"""The edge-aware binder model: the layer as a 2-D elastic body with its free edge.

The binder between the particles is resolved by thickness modes (Legendre
differences, :mod:`.energy`), the lens at its rim and the half-spaces' coupling
(:mod:`.halfspace`, :mod:`.tangential_halfspace`), on a graded radial basis
(:mod:`.basis`). It is within its stated bound of full elasticity in the validated box
(:data:`bindercontact.fastlaw.envelope.BOX`). Compliances per half-joint, m/N; the
binder by its shear modulus G2 and Poisson ratio nu2.

The family's face: :func:`normal_compliance`, :func:`normal_compliance_with_error`
(:mod:`.normal`), :func:`tangential_compliance`, :func:`tangential_compliance_with_error`
(:mod:`.tangential`).
"""

from bindercontact.layer.normal import normal_compliance, normal_compliance_with_error
from bindercontact.layer.tangential import tangential_compliance, tangential_compliance_with_error

__all__ = ["normal_compliance", "normal_compliance_with_error", "tangential_compliance",
           "tangential_compliance_with_error"]
