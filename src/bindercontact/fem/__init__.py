"""Full elasticity of the bonded joint by finite elements (axisymmetric and mode 1).

Needs the ``fem`` extra (gmsh, scikit-fem); the packages are imported on the first
solve, and a missing one raises an ImportError that names the extra. Supported where
its error estimate was verified (:func:`bindercontact.fem.mesh.supported`). Seconds a
solve: the chooser runs it only with ``allow_fem=True``.

The family's face: :func:`normal_compliance`, :func:`normal_compliance_with_error`
(:mod:`.normal`), :func:`tangential_compliance`, :func:`tangential_compliance_with_error`
(:mod:`.tangential`), :func:`twisting_compliance`, :func:`twisting_compliance_with_error`
(:mod:`.torsion`); the mesh and its supported range in :mod:`.mesh`.
"""

from bindercontact.fem.normal import normal_compliance, normal_compliance_with_error
from bindercontact.fem.tangential import tangential_compliance, tangential_compliance_with_error
from bindercontact.fem.torsion import twisting_compliance, twisting_compliance_with_error

__all__ = ["normal_compliance", "normal_compliance_with_error", "tangential_compliance",
           "tangential_compliance_with_error", "twisting_compliance", "twisting_compliance_with_error"]
