"""bindercontact: compliance of two elastic particles bonded by a thin elastic binder.

An executable replication of Zhu, Chang & Rish (1996), "Normal and tangential
compliance for conforming binder contact I: elastic binder", Int. J. Solids Struct.,
and a contact law for discrete element models.

The public face for a DEM code (numpy and scipy only):

* :func:`bond_springs` (:mod:`bindercontact.springs`): kn, ks between the particle
  centres from E1, nu1 (particle) and G2, nu2 (binder) and the bond's geometry, with
  each spring's error bound against full elasticity and the model that served it;
  :class:`BondSprings` its result;
* :func:`bridge` (:mod:`bindercontact.geometry`): h0, a, d of the binder bridge between
  two spheres of radii R1, R2 at a surface gap, from its binder volume or radius;
  :class:`Bridge` its result;
* the errors (:mod:`bindercontact.errors`): :class:`FEMRequired`, raised when contacts
  need FEM and ``allow_fem`` was not set (a :class:`ToleranceNotMet`, itself a
  ValueError), :class:`ToleranceWarning`, :class:`ToleranceError`;
* :data:`CONVENTIONS`: the sign, unit and compliance conventions, as text.

Below the face, one subpackage per model family, each with the same face
(``normal_compliance``, ``normal_compliance_with_error`` or ``_with_bound``, and the
tangential twins): :mod:`bindercontact.reduced` (the paper's eq. (7) and vector model),
:mod:`bindercontact.layer` (the edge-aware binder model), :mod:`bindercontact.fem`
(full elasticity), :mod:`bindercontact.fastlaw` (the tabulated laws);
:mod:`bindercontact.closed_form` holds the paper's formulas, :mod:`bindercontact.chooser`
picks the cheapest model that meets a bound, :mod:`bindercontact.grains` touching
grains and Dvorkin's law, :mod:`bindercontact.dem` the packing, :mod:`bindercontact.cli`
the command.

The names are imported on first use (PEP 562), so ``import bindercontact`` stays cheap.
Modules of the earlier flat layout either still import under their old name
(:data:`_KEPT`) or fail with a message that names the new path (:data:`_MOVED`).
"""

import importlib
import importlib.abc
import importlib.util
import sys

__version__ = "0.1.0"

#: Each public name and the submodule that defines it.
_EXPORTS = {"bond_springs": "springs", "BondSprings": "springs", "bridge": "geometry", "Bridge": "geometry",
            "FEMRequired": "errors", "ToleranceNotMet": "errors", "ToleranceWarning": "errors",
            "ToleranceError": "errors", "CONVENTIONS": "conventions"}

__all__ = ["__version__", *sorted(_EXPORTS)]

#: Old module paths that users have and that still import: old name -> the module now.
_KEPT = {"normal": "reduced.normal", "tangential": "reduced.tangential", "network": "dem.network",
         "yade": "dem.yade", "dvorkin": "grains.dvorkin", "grain_law": "grains.law"}

#: Old module paths that moved: old name -> the new path (an import names it).
_MOVED = {"normal_operators": "reduced.operators", "spheres": "reduced.spheres",
          "layer_basis": "layer.basis", "layer_energy": "layer.energy", "layer_halfspace": "layer.halfspace",
          "layer_tangential": "layer.tangential", "layer_tangential_energy": "layer.tangential_energy",
          "layer_tangential_halfspace": "layer.tangential_halfspace", "fem_mesh": "fem.mesh",
          "fem_tangential": "fem.tangential", "interpolated": "fastlaw.interpolated",
          "corrected": "fastlaw.corrected", "layer_interpolated": "fastlaw.layer_interpolated",
          "envelope": "fastlaw.envelope", "limits": "fastlaw.limits", "cli_laws": "cli.laws",
          "cli_grains": "cli.grains", "cli_chosen": "cli.chosen", "cli_springs": "cli.springs",
          "table_build": "replication.table_build", "table_validation": "replication.table_validation",
          "spheres_check": "replication.spheres_check", "timing": "replication.timing"}


def __getattr__(name):
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)


class _Alias(importlib.abc.Loader):
    """Load an old module path as the module that now holds it (one module object)."""

    def __init__(self, target: str):
        self.target = target

    def create_module(self, spec):
        return importlib.import_module(self.target)

    def exec_module(self, module):
        pass


class _OldPaths(importlib.abc.MetaPathFinder):
    """Resolve the flat layout's module paths: alias the kept ones, name the new path of the rest."""

    def find_spec(self, fullname, path=None, target=None):
        package, _, name = fullname.rpartition(".")
        if package != __name__:
            return None
        if name in _KEPT:
            return importlib.util.spec_from_loader(fullname, _Alias(f"{__name__}.{_KEPT[name]}"))
        if name in _MOVED:
            raise ModuleNotFoundError(f"{fullname} has moved to {__name__}.{_MOVED[name]}; import it from there",
                                      name=fullname)
        return None


if not any(isinstance(finder, _OldPaths) for finder in sys.meta_path):
    sys.meta_path.append(_OldPaths())
