"""The laws at closed-form cost: tables and fits of the slower models, each with its bound.

* :mod:`.interpolated`: the reduced model (eq. (7), the vector model) tabulated;
* :mod:`.corrected`: the paper's closed form with a 5-coefficient correction;
* :mod:`.layer_interpolated`: the edge-aware model, the reduced model times a
  tabulated correction;
* :mod:`.envelope`: the reduced model's bound against full elasticity over the box;
* :mod:`.limits`: the analytic limits the tables are built on.

Every law has the same face: ``normal_compliance``, ``normal_compliance_with_bound``,
``tangential_compliance``, ``tangential_compliance_with_bound``. The tables are
package data (``bindercontact/data``), built by the pipeline's rules and guarded by
tests that rebuild a slice.
"""
