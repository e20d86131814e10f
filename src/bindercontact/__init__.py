"""bindercontact: compliance of two elastic particles bonded by a thin elastic binder.

An executable replication of Zhu, Chang & Rish (1996), "Normal and tangential
compliance for conforming binder contact I: elastic binder", Int. J. Solids Struct.,
and a contact law for discrete element models.

The public face for a DEM code (numpy and scipy only):

* :func:`bond_springs` (:mod:`bindercontact.springs`): kn, ks between the particle
  centres from E1, nu1 (particle) and G2, nu2 (binder) and the bond's geometry, with
  each spring's error bound against full elasticity and the model that served it;
* :func:`bridge` (:mod:`bindercontact.geometry`): h0, a, d of the binder bridge between
  two spheres of radii R1, R2 at a surface gap, from its binder volume or radius;
* :class:`FEMRequired`, raised when contacts need FEM and ``allow_fem`` was not set (a
  :class:`ToleranceNotMet`, itself a ValueError);
* :mod:`bindercontact.yade`: those springs set on a YADE scene's interactions.

The names are imported on first use (PEP 562), so ``import bindercontact`` stays cheap.
"""

import importlib

__version__ = "0.1.0"

#: Each public name and the submodule that defines it.
_EXPORTS = {"bond_springs": "springs", "BondSprings": "springs", "bridge": "geometry", "Bridge": "geometry",
            "FEMRequired": "chooser", "ToleranceNotMet": "chooser"}

__all__ = ["__version__", *sorted(_EXPORTS)]


def __getattr__(name):
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)
