"""Touching grains and cemented contacts: the grain law and Dvorkin's contact-cement law.

* :mod:`.law`: the compliance of two spheres bonded by cement, touching or at a film,
  by the reduced model on the sphere gap (:mod:`bindercontact.reduced.spheres`) or the
  closed forms;
* :mod:`.dvorkin`: Dvorkin's contact-cement law (the fitted factors Sn, St and the
  exact ones) for comparison.
"""
