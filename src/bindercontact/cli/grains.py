"""Text output and JSON keys of ``bindercontact normal|tangential --R R``: the law of two
bonded grains of radius R (:mod:`bindercontact.grains.law`), touching grains (h0 = 0)
included, with Dvorkin's contact-cement factor beside it for a touching pair.
Compliances and stiffnesses in the units of the inputs (SI: m/N, N/m).
"""

from __future__ import annotations

from bindercontact.cli._text import rows as _rows
from bindercontact.cli._text import sig6 as _g
from bindercontact.cli._text import unit_suffixes

#: What the half-gap is for each ``--gap``.
GAP_TEXT = {
    "sphere": "h = h0 + R - sqrt(R^2 - r^2)",
    "parabolic": "h = h0 + r^2/(2 R), the paper's profile with d = a^2/(2 R h0)",
}

#: Keys of ``--R ... --json`` (nested objects written as dotted paths); moduli named by problem.
GRAIN_KEYS = {
    "command": '"normal" or "tangential"',
    "units.*": "unit labels, as without --R",
    "problem": '"normal" or "tangential"',
    "inputs.M1": "grain modulus: E1 (normal) or G1 (tangential)",
    "inputs.nu1": "grain Poisson ratio",
    "inputs.M2": "binder modulus: E2 constrained (normal) or G2 shear (tangential)",
    "inputs.R": "grain radius",
    "inputs.a": "radius of the bonded area (a <= R)",
    "inputs.h0": "half-gap on the axis (0: touching grains)",
    "inputs.gap": '"sphere" or "parabolic"',
    "inputs.d": "a^2/(2 R h0) (null for touching grains, where it is infinite)",
    "closed_form.best": "binder + particle",
    "closed_form.binder": "binder term over the actual gap, rigid grains (0 at h0 = 0)",
    "closed_form.particle": "rigid-binder term C2, eq. (24) / (25)",
    "accurate.compliance": "sphere-gap solution (vector model for tangential)",
    "accurate.error_estimate": "relative error estimate against a second resolution",
    "accurate.tolerance": "the tolerance the estimate is held to",
    "accurate.converged": "error_estimate <= tolerance",
    "spring_stiffness.accurate": "1/(2 C) between the grain centres",
    "spring_stiffness.closed_form_best": "1/(2 C) with the closed form",
    "dvorkin": "null unless h0 = 0; then:",
    "dvorkin.Lambda": "Dvorkin's Lambda_n = 2 E2 (1 - nu1^2)/(pi E1) or Lambda_t = G2/(pi G1)",
    "dvorkin.alpha": "a/R",
    "dvorkin.inside_mapped_box": "Lambda in [0.01, 10] and alpha in [0.02, 0.6] (the box the pipeline maps)",
    "dvorkin.exact_factor": "S_n = 1/(2 pi R E2 C) or S_t = 1/(2 pi R G2 C) from the accurate C",
    "dvorkin.fitted_factor": "Dvorkin's fit, as open_petro_elastic codes it",
    "dvorkin.fitted_compliance": "the compliance the fit stands for (null where the fit is not positive)",
    "dvorkin.fit_error": "fitted/exact - 1",
}

_MODULI = {"normal": ("E1", "grain Young's modulus", "E2", "binder constrained modulus", "Sn"),
           "tangential": ("G1", "grain shear modulus", "G2", "binder shear modulus", "St")}



def _percent(x: float) -> str:
    """A relative error in percent: two decimals up to 1000 %, three significant digits beyond
    (a fit far outside its range is off by many orders of magnitude)."""
    return f"{x:+.2%}" if abs(x) < 10.0 else f"{100.0 * x:+.3g}%"

def _dvorkin_lines(dv: dict, name: str, comp: str) -> list[str]:
    box = "inside" if dv["inside_mapped_box"] else "OUTSIDE"
    fitted = "none (the fit is not positive)" if dv["fitted_compliance"] is None else _g(dv["fitted_compliance"]) + comp
    return [
        "Dvorkin's contact-cement law for this touching pair (open_petro_elastic):",
        *_rows([(f"Lambda = {_g(dv['Lambda'])}, alpha = a/R = {_g(dv['alpha'])}",
                 f"{box} the mapped box Lambda in [0.01, 10], alpha in [0.02, 0.6]"),
                (f"{name} exact (from the accurate C)", _g(dv["exact_factor"])),
                (f"{name} Dvorkin's fit", f"{_g(dv['fitted_factor'])} (fit/exact - 1 = {_percent(dv['fit_error'])})"),
                ("compliance the fit stands for", fitted)]),
    ]


def format_grains(law: dict, labels: dict) -> str:
    """The text report of a :class:`~bindercontact.grains.law.GrainLaw` given as its
    ``as_dict()`` (plus ``command``); ``labels`` the unit labels; 6 significant digits."""
    problem, i, c, acc, k = law["problem"], law["inputs"], law["closed_form"], law["accurate"], law["spring_stiffness"]
    mod, length, comp, stiff = unit_suffixes(labels)
    m1, m1_text, m2, m2_text, factor = _MODULI[problem]
    touching = i["h0"] == 0.0
    delta = "delta_x" if problem == "tangential" else "delta"
    status = "converged" if acc["converged"] else "NOT converged: the value is unreliable"
    lines = [
        f"{problem} contact law of two bonded grains ({'touching' if touching else 'separated by a gap'})",
        "inputs:",
        *_rows([(f"{m1:<3} = {_g(i['M1'])}{mod}", m1_text), (f"nu1 = {_g(i['nu1'])}", "grain Poisson ratio"),
                (f"{m2:<3} = {_g(i['M2'])}{mod}", m2_text), (f"R   = {_g(i['R'])}{length}", "grain radius"),
                (f"a   = {_g(i['a'])}{length}", "radius of the bonded area"),
                (f"h0  = {_g(i['h0'])}{length}", "half-gap on the axis"),
                (f"gap = {i['gap']}", GAP_TEXT[i["gap"]]),
                (f"d   = {'inf' if touching else _g(i['d'])}", "a^2/(2 R h0)")], width=24),
        f"compliance C = {delta}/P ({delta}: one grain's centroid to the mid-plane)",
        *_rows([("closed form, binder + particle", _g(c["best"]) + comp),
                ("  binder part (rigid grains, the actual gap)", _g(c["binder"]) + comp),
                ("  particle part C2 (rigid binder)", _g(c["particle"]) + comp),
                (f"accurate sphere-gap solution{' (vector model)' if problem == 'tangential' else ''}",
                 _g(acc["compliance"]) + comp)]),
        f"    error estimate {acc['error_estimate']:.1e} (tolerance {acc['tolerance']:.0e}): {status}",
        "spring between grain centres, k = 1/(2 C)",
        *_rows([("from the accurate solution", _g(k["accurate"]) + stiff),
                ("from the closed form", _g(k["closed_form_best"]) + stiff)]),
    ]
    if law["dvorkin"] is not None:
        lines += _dvorkin_lines(law["dvorkin"], factor, comp)
    elif touching:
        lines.append("Dvorkin's comparison not computed")
    else:
        lines.append("Dvorkin's contact-cement law applies to touching grains (h0 = 0) only")
    return "\n".join(lines) + "\n"
