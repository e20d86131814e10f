r"""The contact law that chooses its model: the cheapest one whose error bound meets a tolerance.

:func:`normal` and :func:`tangential` (re-exported by :mod:`bindercontact.contact_law`)
return, for arrays of joints (arguments broadcast), the compliance C = delta/P (delta
one particle's centroid relative to the mid-plane), the spring between the particle
centres k = 1/(2 C), a relative error bound against full elasticity and the model
that served each element. Models, cheapest first (:data:`MODELS`):

* ``closed_form``: the paper's best estimate C1 + C2, eqs. (42)/(43);
* ``corrected``: the 5-coefficient corrected closed form (:mod:`bindercontact.fastlaw.corrected`);
* ``interpolated``: the reduced model (eq. (7) / the vector model) at closed-form cost
  (:mod:`bindercontact.fastlaw.interpolated`);
* ``layer_interpolated``: the edge-aware binder model at closed-form cost, the reduced
  model times a tabulated correction (:mod:`bindercontact.fastlaw.layer_interpolated`);
* ``layer``: the edge-aware binder model (:mod:`bindercontact.layer.normal`,
  :mod:`bindercontact.layer.tangential`), about 20 ms a contact;
* ``fem``: full elasticity (:mod:`bindercontact.fem.normal`), seconds a contact
  (:data:`FEM_SECONDS`); run only with ``allow_fem=True``, and offered only in its
  supported range (h0/a in [1e-3, 5], G1/G2 in [1e-9, 1e6],
  :func:`bindercontact.fem.mesh.supported`), where its error estimate was verified.

Bounds (relative, dimensionless). The first three differ from the reduced model by a
numerical error ``e_n`` known exactly per contact (``|C/C_interpolated - 1|`` plus the
table's bound); the reduced model differs from elasticity by at most the envelope
``e_m`` (:func:`bindercontact.fastlaw.envelope.modelling_bound`); their bound is
``e_n + e_m + e_n e_m``. ``layer_interpolated`` carries its own bound against full
elasticity (its table's bound against the layer model combined with the tabulated layer
bound, :func:`bindercontact.fastlaw.layer_interpolated.normal_compliance_with_bound`). The layer model's bound is
:func:`bindercontact.fastlaw.envelope.layer_bound` of its mode estimate; FEM's its two-mesh
error estimate. The envelope and the layer bound are validated only in the layer
model's box (:data:`bindercontact.fastlaw.envelope.BOX`), the envelope also for thin binders down
to h0/a = :data:`bindercontact.fastlaw.envelope.THIN_H0`; outside it the cheap models', the
tabulated layer model's and the layer's bounds are NaN (unknown) and only FEM can serve a tolerance,
inside its supported range; elsewhere :class:`ToleranceNotMet` names the element and the
ranges. ``rtol`` is a real number in (0, 1).

Without ``nu2`` the modelling error is unknown: the interpolated law serves, ``error``
is NaN and ``modelling_error_known`` is False; ``rtol`` then raises. With ``nu2`` and
no ``rtol`` each contact is served by the model of smallest bound among those at table
cost (:data:`TABLE_MODELS`; in the box that is ``layer_interpolated`` nearly
everywhere); outside the box every bound is NaN and the interpolated reduced model
serves, with NaN.

No silent FEM. Contacts that only FEM can serve (outside the box, or inside it with a
tolerance below the layer model's bound) raise :class:`FEMRequired` naming how many
there are, which bound of the box they exceed and the FEM cost at
:data:`FEM_SECONDS` a contact, unless ``allow_fem=True``; then FEM runs contact by
contact, its cost estimate and its progress printed to stderr.

Geometry (``h0``, ``d``, ``a``), ``nu2``, ``rtol`` and ``allow_fem`` are keyword-only.
Units: any consistent set; E1 Young's modulus, E2 the binder's constrained modulus,
G1, G2 shear moduli.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field

import numpy as np

from bindercontact import closed_form, moduli
from bindercontact._checks import broadcast, flag, poisson_ratio, positive, shape_parameter, tolerance
from bindercontact.errors import FEMRequired, ToleranceNotMet
from bindercontact.fastlaw import corrected, envelope, interpolated, layer_interpolated
from bindercontact.fem.mesh import range_text as fem_range_text
from bindercontact.fem.mesh import supported as fem_supported
from bindercontact.layer import normal as layer
from bindercontact.layer import tangential as layer_tangential

#: Wall seconds of one FEM solve with its error estimate (two meshes), one thread, cold mesh cache:
#: the largest of four asphalt-mastic geometries of ``workflow/benchmarks/fem_cost.py`` (median 0.95 s
#: normal, 2.2 s tangential, on a 2-core machine shared with other work).
FEM_SECONDS = {"normal": 1.4, "tangential": 2.8}


@dataclass(frozen=True)
class ChosenLaw:
    """The chosen law's values (arrays of the broadcast shape).

    ``compliance`` C (length/force), ``stiffness`` 1/(2 C) between the particle centres
    (force/length), ``error`` relative bound against full elasticity (NaN: unknown),
    ``model`` the name of the model that served each element, ``bounds`` each model's
    bound where it was evaluated (NaN elsewhere or unknown), ``rtol`` the tolerance
    (None: none asked), ``modelling_error_known`` False when ``nu2`` was not given,
    ``note`` a sentence on what the bound covers.
    """

    compliance: np.ndarray
    stiffness: np.ndarray
    error: np.ndarray
    model: np.ndarray
    bounds: dict = field(repr=False)
    rtol: float | None
    modelling_error_known: bool
    note: str

    def as_dict(self) -> dict:
        """A JSON-ready dict (lists for arrays, floats for scalars; NaN as None)."""
        def plain(x):
            x = np.asarray(x)
            if x.dtype.kind == "f":
                x = np.where(np.isfinite(x), x, None)
            return x.tolist()
        return {"compliance": plain(self.compliance), "stiffness": plain(self.stiffness), "error": plain(self.error),
                "model": plain(self.model), "bounds": {k: plain(v) for k, v in self.bounds.items()},
                "rtol": self.rtol, "modelling_error_known": self.modelling_error_known, "note": self.note}


def _combined(e_num, e_model):
    return e_num + e_model + e_num * e_model


def _rtol(rtol, nu2):
    if rtol is None:
        return None
    if nu2 is None:
        raise ValueError("rtol needs nu2, the binder's Poisson ratio: without it the modelling error of every "
                         "model but FEM is unknown (pass nu2=...)")
    return tolerance("rtol", rtol)


def _most_accurate(values, bounds, shape) -> ChosenLaw:
    """Each element served by the table-cost model of smallest bound; the interpolated
    reduced model, bound NaN, where no bound is known (outside the box)."""
    stack = np.stack([np.where(np.isnan(bounds[m]), np.inf, bounds[m]) for m in TABLE_MODELS])
    best = np.argmin(stack, axis=0)
    known = np.isfinite(np.min(stack, axis=0))
    best = np.where(known, best, TABLE_MODELS.index("interpolated"))
    C = np.choose(best, [values[m] for m in TABLE_MODELS])
    err = np.where(known, np.choose(best, [bounds[m] for m in TABLE_MODELS]), np.nan)
    model = np.asarray(TABLE_MODELS, dtype=object)[best]
    note = ("no rtol: each element served by the model of smallest bound among those at table cost "
            f"({', '.join(TABLE_MODELS)}); the interpolated reduced model, bound NaN, outside the validated box")
    return ChosenLaw(C, 1.0 / (2.0 * C), err, model, bounds, None, True, note)


def _choose(joint: _Joint, rtol, allow_fem) -> ChosenLaw:
    """Each element served by the first model of :data:`METHODS` whose bound meets ``rtol``
    (without ``rtol``: the table-cost model of smallest bound); a :class:`ChosenLaw`."""
    shape = joint.reduced[0].shape
    if joint.envelope is None:  # nu2 not given
        C = joint.reduced[0]
        return ChosenLaw(C, 1.0 / (2.0 * C), np.full(shape, np.nan), np.full(shape, "interpolated", dtype=object),
                         {}, None, False, "nu2 not given: the modelling error against full elasticity is unknown; "
                         "the value is the reduced model's")
    values, bounds = {}, {}
    for name in TABLE_MODELS:
        values[name], bounds[name] = METHODS[name].serve(joint)
    if rtol is None:
        return _most_accurate(values, bounds, shape)
    C = np.full(shape, np.nan)
    err = np.full(shape, np.nan)
    model = np.full(shape, "", dtype=object)
    open_ = np.ones(shape, bool)
    for name in TABLE_MODELS:
        ok = open_ & (bounds[name] <= rtol)
        C[ok], err[ok], model[ok] = values[name][ok], bounds[name][ok], name
        open_ &= ~ok
    for name in MODELS[len(TABLE_MODELS):]:
        method = METHODS[name]
        bounds[name] = np.full(shape, np.nan)
        todo = open_ & method.offered(joint)
        if not todo.any():
            continue
        if method.fem and not allow_fem:
            raise _fem_required(joint.problem, todo, rtol, joint.h0 / joint.a, joint.nu2, joint.ratio, joint.d,
                                joint.nu1)
        Cm, b = method.serve(joint, todo)
        bounds[name][todo] = b
        ok = np.zeros(shape, bool)
        ok[todo] = b <= rtol
        C[ok], err[ok], model[ok] = Cm[ok[todo]], b[ok[todo]], name
        open_ &= ~ok
    if open_.any():
        raise _not_met(joint, open_, rtol, bounds["fem"])
    note = ("each element served by the cheapest model whose bound (numerical plus modelling error against full "
            f"elasticity) is <= rtol = {rtol:g}")
    return ChosenLaw(C, 1.0 / (2.0 * C), err, model, bounds, rtol, True, note)


def _not_met(joint: _Joint, open_, rtol, fem_bound) -> ToleranceNotMet:
    """The error for the first element that no model, FEM included, serves within ``rtol``."""
    shape = open_.shape
    i = np.unravel_index(np.flatnonzero(open_)[0], shape)
    element = f"element {tuple(int(k) for k in i)}" if shape else "the joint"
    where = (f"{element} (h0/a={float(joint.h0[i] / joint.a[i]):.4g}, nu2={float(joint.nu2[i])!r}, "
             f"{'E1/E2' if joint.problem == 'normal' else 'G1/G2'}={float(joint.ratio[i]):.4g})")
    if np.isnan(fem_bound[i]):
        return ToleranceNotMet(f"rtol={rtol!r} is not met at {where}: no cheaper model meets it and the joint is "
                               "outside the FEM's supported range; outside the layer model's validated box no "
                               f"model's bound is known (allowed: joints with {fem_range_text()}, or a larger "
                               "rtol)")
    return ToleranceNotMet(f"rtol={rtol!r} is not met at {where}: FEM's error estimate there is "
                           f"{float(fem_bound[i]):.3g} (allowed: rtol above it)")


def box_names(problem: str) -> dict:
    """The validated box's axes by name (keys of :data:`bindercontact.fastlaw.envelope.BOX`),
    the ratio E1/M2 or G1/G2."""
    return {"h0": "h0/a", "nu2": "nu2", "ratio": "E1/M2" if problem == "normal" else "G1/G2", "d": "d", "nu1": "nu1"}


def _outside_box(problem, mask, h0_over_a, nu2, ratio, d, nu1) -> dict:
    """Per bound of the box (``"h0/a above 0.25"``, ...): how many elements of ``mask`` lie beyond it."""
    out, names = {}, box_names(problem)
    for (key, (lo, hi)), x in zip(envelope.BOX.items(), (h0_over_a, nu2, ratio, d, nu1)):
        x = np.asarray(x, float)[mask]
        for side, n in (("below", int(np.sum(x < lo - envelope.SLACK * abs(lo)))),
                        ("above", int(np.sum(x > hi + envelope.SLACK * abs(hi))))):
            if n:
                out[f"{names[key]} {side} {lo if side == 'below' else hi:g}"] = n
    return out


def _fem_required(problem, mask, rtol, h0_over_a, nu2, ratio, d, nu1) -> FEMRequired:
    """The error raised when ``mask``'s contacts need FEM and ``allow_fem`` is False."""
    n = int(mask.sum())
    outside = _outside_box(problem, mask, h0_over_a, nu2, ratio, d, nu1)
    inside = n - int(np.sum(mask & ~envelope.in_box(h0_over_a, nu2, ratio, d, nu1)))
    where = [f"{k}: {v}" for k, v in outside.items()]
    if inside:
        where.append(f"inside the box, the layer model's bound above rtol: {inside}")
    first = "" if mask.ndim == 0 else \
        f" (first at element {tuple(int(k) for k in np.unravel_index(np.flatnonzero(mask)[0], mask.shape))})"
    seconds = n * FEM_SECONDS[problem]
    names = box_names(problem)
    box = ", ".join(f"{names[k]} in [{lo:g}, {hi:g}]" for k, (lo, hi) in envelope.BOX.items())
    return FEMRequired(
        f"{n} {problem} contact(s) need FEM to meet rtol={rtol:g}{first}; outside the "
        f"validated box (allowed without FEM: {box}) only FEM has a known error: {'; '.join(where)}. FEM costs about "
        f"{FEM_SECONDS[problem]:g} s a contact, {seconds:.3g} s for these on one thread: pass allow_fem=True to "
        "run it, or rtol=None for the table-cost model with its bound (NaN outside the box)",
        n, seconds, outside)


def _fem_one_by_one(f, args, problem) -> tuple[np.ndarray, np.ndarray]:
    """FEM at each element of the 1-d ``args``, its estimate and progress printed to stderr."""
    n = args[0].size
    print(f"bindercontact: {n} {problem} FEM solve(s), estimated {n * FEM_SECONDS[problem]:.3g} s "
          f"({FEM_SECONDS[problem]:g} s each, one thread)", file=sys.stderr, flush=True)
    C, est = np.empty(n), np.empty(n)
    every, start = max(1, n // 20), time.perf_counter()
    for k, i in enumerate(np.lexsort((args[5], args[4] / args[6]))):  # one geometry after another
        particle, nu1, G2, nu2, h0, d, a = (x[i] for x in args)
        C[i], est[i] = (float(x) for x in f(particle, nu1, G2, nu2, h0=h0, d=d, a=a))
        if (k + 1) % every == 0 or k + 1 == n:
            print(f"bindercontact: {k + 1} of {n} FEM solves, {time.perf_counter() - start:.0f} s",
                  file=sys.stderr, flush=True)
    return C, est


def _shear_ratio(problem, ratio, nu1, nu2):
    """G1/G2 from the chooser's stiffness ratio (E1/E2 with E2 constrained, or G1/G2)."""
    if problem == "tangential":
        return ratio
    return ratio * moduli.constrained_modulus(1.0, nu2) / (2.0 * (1.0 + nu1))


# ------------------------------------------------------------ the joint -------
@dataclass(frozen=True)
class _Joint:
    """One load's broadcast inputs, and what the models' bounds share.

    ``particle`` E1 (normal) or G1 (tangential), ``binder`` the binder modulus of the
    reduced model (E2 = M2, constrained, or G2), ``G2`` its shear modulus, ``nu2`` its
    Poisson ratio (zeros where not given); ``reduced`` (C, bound) of the interpolated
    reduced model; ``envelope`` the reduced model's modelling bound against full
    elasticity (:func:`bindercontact.fastlaw.envelope.modelling_bound`; None without nu2).
    """

    problem: str
    particle: np.ndarray
    nu1: np.ndarray
    binder: np.ndarray
    G2: np.ndarray
    nu2: np.ndarray
    h0: np.ndarray
    d: np.ndarray
    a: np.ndarray
    reduced: tuple
    envelope: np.ndarray | None

    @property
    def ratio(self) -> np.ndarray:
        """E1/E2 (normal, E2 constrained) or G1/G2: the stiffness ratio of the box."""
        return _stiffness_ratio(self.particle, self.binder)

    @property
    def geometry(self) -> dict:
        """h0, d, a as the laws take them (keyword-only)."""
        return {"h0": self.h0, "d": self.d, "a": self.a}

    def law(self, module, suffix: str = ""):
        """``module``'s ``<problem>_compliance<suffix>``."""
        return getattr(module, f"{self.problem}_compliance{suffix}")

    def joint_args(self, mask) -> tuple:
        """(E1 or G1, nu1, G2, nu2, h0, d, a) at the elements of ``mask``, as the layer model and FEM take them."""
        ratio = self.ratio[mask]
        G2, nu2 = self.G2[mask], self.nu2[mask]
        particle = ratio * (moduli.constrained_modulus(G2, nu2) if self.problem == "normal" else G2)
        return particle, self.nu1[mask], G2, nu2, self.h0[mask], self.d[mask], self.a[mask]


def _joint(problem, particle, nu1, binder, G2, h0, d, a, nu2, nu2_given) -> _Joint:
    """The joint of one load, with the interpolated reduced model and (given nu2) its envelope."""
    reduced = tuple(np.asarray(x) for x in getattr(interpolated, f"{problem}_compliance_with_bound")(
        particle, nu1, binder, h0=h0, d=d, a=a))
    ratio = _stiffness_ratio(particle, binder)
    e_m = envelope.modelling_bound(problem, h0 / a, nu2, ratio, d, nu1) if nu2_given else None
    return _Joint(problem, particle, nu1, binder, G2, nu2, h0, d, a, reduced, e_m)


def _stiffness_ratio(particle, binder) -> np.ndarray:
    """particle/binder modulus; inf beyond float64 (outside the box: the laws name such inputs themselves)."""
    with np.errstate(over="ignore", divide="ignore"):
        return particle / binder


# ------------------------------------------------------------ the models ------
def _against_reduced(joint: _Joint, C) -> np.ndarray:
    """A cheap model's bound: its difference from the interpolated reduced model, plus that
    model's table bound, combined with the reduced model's modelling bound."""
    return _combined(np.abs(C / joint.reduced[0] - 1.0) + joint.reduced[1], joint.envelope)


def _serve_closed_form(joint: _Joint):
    C = np.asarray(joint.law(closed_form)(joint.particle, joint.nu1, joint.binder, **joint.geometry, estimate="best"))
    return C, _against_reduced(joint, C)


def _serve_corrected(joint: _Joint):
    C = np.asarray(joint.law(corrected)(joint.particle, joint.nu1, joint.binder, **joint.geometry))
    return C, _against_reduced(joint, C)


def _serve_interpolated(joint: _Joint):
    return joint.reduced[0], _combined(joint.reduced[1], joint.envelope)


def _serve_layer_interpolated(joint: _Joint):
    return tuple(np.asarray(x) for x in joint.law(layer_interpolated, "_with_bound")(
        joint.particle, joint.nu1, joint.binder, **joint.geometry, nu2=joint.nu2))


def _serve_layer(joint: _Joint, mask):
    solver = layer.normal_compliance_with_error if joint.problem == "normal" else \
        layer_tangential.tangential_compliance_with_error
    particle, nu1, G2, nu2, h0, d, a = joint.joint_args(mask)
    C, est = solver(particle, nu1, G2, nu2, h0=h0, d=d, a=a)
    return np.asarray(C), envelope.layer_bound(est)


def _serve_fem(joint: _Joint, mask):
    from bindercontact import fem  # the FEM packages are imported only when FEM serves

    return _fem_one_by_one(joint.law(fem, "_with_error"), joint.joint_args(mask), joint.problem)


def _in_box(joint: _Joint):
    """Where the layer model's bound is known: its validated box."""
    return envelope.in_box(joint.h0 / joint.a, joint.nu2, joint.ratio, joint.d, joint.nu1)


def _fem_supported(joint: _Joint):
    """Where FEM's error estimate was verified (:func:`bindercontact.fem.mesh.supported`)."""
    return fem_supported(joint.h0 / joint.a, _shear_ratio(joint.problem, joint.ratio, joint.nu1, joint.nu2))


@dataclass(frozen=True)
class Method:
    """A model the chooser serves (an entry of :data:`METHODS`).

    ``serve(joint)`` gives (C, bound) at every element for a table-cost model
    (``table_cost``), ``serve(joint, mask)`` at the elements of ``mask`` for a solver,
    which runs only where ``offered(joint)``; ``fem``: it needs ``allow_fem=True``.
    """

    name: str
    table_cost: bool
    serve: object
    offered: object = None
    fem: bool = False


#: The chooser's registry of models, cheapest first: a new model family is one entry here.
METHODS = {m.name: m for m in (
    Method("closed_form", True, _serve_closed_form),
    Method("corrected", True, _serve_corrected),
    Method("interpolated", True, _serve_interpolated),
    Method("layer_interpolated", True, _serve_layer_interpolated),
    Method("layer", False, _serve_layer, _in_box),
    Method("fem", False, _serve_fem, _fem_supported, fem=True),
)}

#: The models' names, cheapest first.
MODELS = tuple(METHODS)

#: The models whose cost is that of a table look-up (no solver runs).
TABLE_MODELS = tuple(name for name, m in METHODS.items() if m.table_cost)


# ------------------------------------------------------------ the laws --------
def normal(E1, nu1, E2, *, h0, d, a, nu2=None, rtol=None, allow_fem=False) -> ChosenLaw:
    """Normal compliance of the joint by the cheapest model meeting ``rtol`` (module docstring).

    E1: particle Young's modulus; nu1 its Poisson ratio; E2: binder's CONSTRAINED
    modulus 2 G2 (1 - nu2)/(1 - 2 nu2); h0, d, a: eq. (1), keyword-only, no default;
    nu2: the binder's Poisson ratio (None: modelling error unknown); rtol: relative
    tolerance (needs nu2; None: the most accurate model at table cost); allow_fem: let
    FEM serve the contacts that need it (else :class:`FEMRequired`). Arguments
    broadcast; any consistent units.
    """
    rtol = _rtol(rtol, nu2)
    arrays = broadcast(E1=positive("E1", E1), nu1=poisson_ratio("nu1", nu1), E2=positive("E2", E2),
                       h0=positive("h0", h0), d=shape_parameter(d), a=positive("a", a),
                       nu2=poisson_ratio("nu2", 0.0 if nu2 is None else nu2))
    E1, nu1, E2, h0, d, a, nu2_a = arrays
    G2 = moduli.shear_from_constrained(E2, nu2_a)
    joint = _joint("normal", E1, nu1, E2, G2, h0, d, a, nu2_a, nu2 is not None)
    return _choose(joint, rtol, flag("allow_fem", allow_fem))


def tangential(G1, nu1, G2, *, h0, d, a, nu2=None, rtol=None, allow_fem=False) -> ChosenLaw:
    """Tangential compliance of the joint by the cheapest model meeting ``rtol`` (module docstring).

    G1, G2: particle and binder shear moduli; nu1 the particle's Poisson ratio; h0, d,
    a: eq. (1), keyword-only, no default; nu2, rtol, allow_fem as :func:`normal`.
    Arguments broadcast; any consistent units.
    """
    rtol = _rtol(rtol, nu2)
    arrays = broadcast(G1=positive("G1", G1), nu1=poisson_ratio("nu1", nu1), G2=positive("G2", G2),
                       h0=positive("h0", h0), d=shape_parameter(d), a=positive("a", a),
                       nu2=poisson_ratio("nu2", 0.0 if nu2 is None else nu2))
    G1, nu1, G2, h0, d, a, nu2_a = arrays
    joint = _joint("tangential", G1, nu1, G2, G2, h0, d, a, nu2_a, nu2 is not None)
    return _choose(joint, rtol, flag("allow_fem", allow_fem))
