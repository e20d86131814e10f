"""Text output and JSON keys of ``bindercontact normal`` and ``tangential`` (one joint of
the paper's profile; :mod:`bindercontact.contact_law`): the unit labels, the documented
keys of ``--json`` and the text reports. Numbers to 6 significant digits; compliances and
stiffnesses in the units of the inputs (SI: m/N, N/m).
"""

from __future__ import annotations

from bindercontact.cli._text import rows as _rows
from bindercontact.cli._text import sig6 as _g
from bindercontact.cli._text import unit_suffixes

#: Labels of the quantities printed, per unit system.
UNITS = {
    "SI": {"modulus": "Pa", "length": "m", "compliance": "m/N", "stiffness": "N/m"},
    "consistent": {"modulus": "stress", "length": "length", "compliance": "length/force",
                   "stiffness": "force/length"},
}

#: Error estimates below this are shown as "< 1e-12": they are at roundoff and their
#: digits depend on the BLAS in use (the JSON output keeps the computed value).
ROUNDOFF_DISPLAY = 1e-12

#: Keys of ``normal --json`` (nested objects written as dotted paths).
NORMAL_KEYS = {
    "command": '"normal"',
    "units.modulus": "unit label of moduli (set by --units)",
    "units.length": "unit label of lengths",
    "units.compliance": "unit label of compliances",
    "units.stiffness": "unit label of stiffnesses",
    "inputs.E1": "particle Young's modulus",
    "inputs.nu1": "particle Poisson ratio",
    "inputs.E2": "binder constrained modulus",
    "inputs.a": "radius of the bonded area",
    "inputs.h0": "binder thickness on the axis, particle to mid-plane",
    "inputs.d": "shape parameter of eq. (1)",
    "inputs.nu2": "binder Poisson ratio, or null",
    "closed_form.best": "C1z + C2z, eq. (42)",
    "closed_form.lower": "b2 C1z + C2z, eq. (39)",
    "closed_form.upper": "C1z + b1 C2z, eq. (31)",
    "closed_form.binder": "C1z, eq. (20) (rigid particle)",
    "closed_form.particle": "C2z, eq. (24) (rigid binder)",
    "accurate.compliance": "numerical solution of eq. (7)",
    "accurate.error_estimate": "relative error estimate |C - C_check|/|C|, C_check at a coarser resolution",
    "accurate.tolerance": "the tolerance the estimate is held to",
    "accurate.converged": "error_estimate <= tolerance",
    "interpolated.compliance": "eq. (7) from its interpolation table (closed_form estimate 'interpolated')",
    "interpolated.error_bound": "its validated relative error bound against the accurate solver at the table's "
                                "reference resolution (against accurate.compliance: plus accurate.error_estimate)",
    "corrected.compliance": "corrected closed form, C1z + C2z times a fitted correction (estimate 'corrected')",
    "corrected.error_bound": "its validated relative error bound against the accurate solver",
    "spring_stiffness.accurate": "1/(2 C) with C of eq. (7)",
    "spring_stiffness.closed_form_best": "1/(2 C) with C of eq. (42)",
    "interface_shear.bonded_over_frictionless": "bonded over frictionless rigid punch stiffness, exact",
    "interface_shear.particle_part_change": "-(1 - 1/that ratio) C2z/(C1z + C2z)",
    "binder_moduli.shear": "binder shear modulus G2 from E2 and nu2 (binder_moduli is null without --nu2)",
    "binder_moduli.youngs": "binder Young's modulus 2 G2 (1 + nu2)",
    "fem.compliance": "C by finite elements (fem is null without --fem)",
    "fem.error_estimate": "relative error estimate |C - C_check|/|C|, C_check on a coarser mesh",
    "fem.error_of_accurate": "C/C_FEM - 1 with C of eq. (7)",
    "fem.error_of_best": "C/C_FEM - 1 with C of eq. (42)",
    "fem.spring_stiffness": "1/(2 C_FEM)",
}

#: Keys of ``tangential --json``.
TANGENTIAL_KEYS = {
    "command": '"tangential"',
    "units.modulus": "unit label of moduli (set by --units)",
    "units.length": "unit label of lengths",
    "units.compliance": "unit label of compliances",
    "units.stiffness": "unit label of stiffnesses",
    "inputs.G1": "particle shear modulus",
    "inputs.nu1": "particle Poisson ratio",
    "inputs.G2": "binder shear modulus",
    "inputs.a": "radius of the bonded area",
    "inputs.h0": "binder thickness on the axis, particle to mid-plane",
    "inputs.d": "shape parameter of eq. (1)",
    "inputs.model": '"vector" or "scalar"',
    "closed_form.best": "C1x + C2x, eq. (43)",
    "closed_form.lower": "b2 C1x + C2x, eq. (41)",
    "closed_form.upper": "C1x + 2 b1/(2 - nu1) C2x, eq. (35)",
    "closed_form.binder": "C1x, eq. (21) (rigid particle)",
    "closed_form.particle": "C2x, eq. (25) (rigid binder)",
    "accurate.compliance": "solution of eqs. (10)-(14), the chosen model",
    "accurate.error_estimate": "relative error estimate |C - C_check|/|C|, C_check at a coarser resolution",
    "accurate.tolerance": "the tolerance the estimate is held to",
    "accurate.converged": "error_estimate <= tolerance",
    "interpolated.compliance": "vector model from its interpolation table (whatever --model)",
    "interpolated.error_bound": "its validated relative error bound against the accurate vector model at the "
                                "table's reference resolution (against accurate.compliance: plus its estimate)",
    "corrected.compliance": "corrected closed form of the vector model, C1x + C2x times a fitted correction",
    "corrected.error_bound": "its validated relative error bound against the accurate vector model",
    "spring_stiffness.accurate": "1/(2 C) with C of the accurate solution",
    "spring_stiffness.closed_form_best": "1/(2 C) with C of eq. (43)",
}


#: The tangential models of ``tangential --model``.
TANGENTIAL_MODELS = {
    "vector": "both traction components, the full Cerruti tensor",
    "scalar": "eq. (12) as posed, x-traction only, Fourier modes truncated",
}


def _pct(x) -> str:
    return f"{100.0 * x:+.3g} %"


def _estimate(x) -> str:
    return f"< {ROUNDOFF_DISPLAY:.0e}" if x < ROUNDOFF_DISPLAY else f"{x:.1e}"


def _inputs_block(units: str, inputs: dict, mod: str, length: str, moduli: list) -> list[str]:
    """The inputs table: the two moduli and nu1 (named in ``moduli``), then a, h0, d."""
    rows = [(f"{name:<3} = {_g(inputs[name])}{'' if name == 'nu1' else mod}", meaning) for name, meaning in moduli]
    rows += [
        (f"a   = {_g(inputs['a'])}{length}", "radius of the bonded area"),
        (f"h0  = {_g(inputs['h0'])}{length}", "binder thickness on the axis"),
        (f"d   = {_g(inputs['d'])}", "shape parameter, h = h0 (1 + d r^2/a^2)"),
    ]
    return [f"inputs ({'SI units' if units == 'SI' else 'consistent units'}):", *_rows(rows, width=24)]


def _accurate_lines(acc) -> list[str]:
    status = "converged" if acc["converged"] else "NOT converged: the value is unreliable"
    return [f"    error estimate {_estimate(acc['error_estimate'])} (tolerance {acc['tolerance']:.0e}): {status}"]


def _fast_rows(law: dict, what: str, comp: str) -> list[str]:
    """The interpolated and corrected laws of ``what`` with their error bounds."""
    i, c = law["interpolated"], law["corrected"]
    return _rows([(f"interpolated {what}, error <= {i['error_bound']:.0e}", _g(i["compliance"]) + comp),
                  (f"corrected closed form, error <= {c['error_bound']:.0e}", _g(c["compliance"]) + comp)])


def format_normal(law: dict, units: str = "SI") -> str:
    """The text report of a :class:`~bindercontact.contact_law.NormalLaw` given as its
    ``as_dict()``; numbers to 6 significant digits."""
    i, c, acc, k = law["inputs"], law["closed_form"], law["accurate"], law["spring_stiffness"]
    mod, length, comp, stiff = unit_suffixes(UNITS[units])
    lines = [
        "normal contact law of a particle-binder joint (Zhu, Chang & Rish 1996)",
        *_inputs_block(units, i, mod, length, [("E1", "particle Young's modulus"),
                                               ("nu1", "particle Poisson ratio"),
                                               ("E2", "binder constrained modulus")]),
        "compliance C = delta/P (delta: one particle's centroid to the mid-plane)",
        *_rows([
            ("closed form, best estimate C1z + C2z, eq. (42)", _g(c["best"]) + comp),
            ("  lower bound b2 C1z + C2z, eq. (39)", _g(c["lower"]) + comp),
            ("  upper bound C1z + b1 C2z, eq. (31)", _g(c["upper"]) + comp),
            ("  binder part C1z, eq. (20) (rigid particle)", _g(c["binder"]) + comp),
            ("  particle part C2z, eq. (24) (rigid binder)", _g(c["particle"]) + comp),
            ("accurate solution of eq. (7)", _g(acc["compliance"]) + comp),
        ]),
        *_accurate_lines(acc),
        *_fast_rows(law, "eq. (7)", comp),
        "spring between particle centres, k = 1/(2 C) (centre-to-centre approach 2 delta)",
        *_rows([("from eq. (7)", _g(k["accurate"]) + stiff), ("from eq. (42)", _g(k["closed_form_best"]) + stiff)]),
        "modelling error: eq. (7) leaves out the binder's bulging at its free edge and the",
        "shear on the bonded interface",
    ]
    shear = law["interface_shear"]
    lines += [
        f"  interface shear (computed for nu1): a bonded rigid punch is {_g(shear['bonded_over_frictionless'])} times",
        "    as stiff as a frictionless one (exact); through the particle part this changes C",
        f"    by {_pct(shear['particle_part_change'])} "
        "(an indication of scale from the rigid-binder limit, not a bound)",
    ]
    if law["binder_moduli"] is None:
        lines += ["  binder bulging: needs the binder's Poisson ratio; pass --nu2 NU2 --fem to compute",
                  "    the error of eqs. (7) and (42) for these inputs by finite elements"]
        return "\n".join(lines) + "\n"
    b = law["binder_moduli"]
    lines += [
        f"  binder with nu2 = {_g(i['nu2'])} (E2 its constrained modulus):",
        *_rows([("  shear modulus G2 = E2 (1 - 2 nu2)/(2 (1 - nu2))", _g(b["shear"]) + mod),
                ("  Young's modulus 2 G2 (1 + nu2)", _g(b["youngs"]) + mod)]),
    ]
    f = law["fem"]
    if f is None:
        lines += ["  binder bulging: not estimated; pass --fem to compute the error of eqs. (7) and (42)",
                  "    for these inputs by finite elements"]
        return "\n".join(lines) + "\n"
    lines += [
        "  full elasticity by finite elements, computed for these inputs (bonded interface,",
        "  free binder edge, axisymmetric):",
        *_rows([
            ("  C by FEM", f"{_g(f['compliance'])}{comp} (relative error estimate {f['error_estimate']:.1e})"),
            ("  error of eq. (7), C/C_FEM - 1", _pct(f["error_of_accurate"])),
            ("  error of eq. (42), C/C_FEM - 1", _pct(f["error_of_best"])),
            ("  spring k = 1/(2 C_FEM)", _g(f["spring_stiffness"]) + stiff),
        ]),
    ]
    return "\n".join(lines) + "\n"


def format_tangential(law: dict, units: str = "SI") -> str:
    """The text report of a :class:`~bindercontact.contact_law.TangentialLaw` given as its
    ``as_dict()``; numbers to 6 significant digits."""
    i, c, acc, k = law["inputs"], law["closed_form"], law["accurate"], law["spring_stiffness"]
    mod, length, comp, stiff = unit_suffixes(UNITS[units])
    lines = [
        "tangential contact law of a particle-binder joint (Zhu, Chang & Rish 1996)",
        *_inputs_block(units, i, mod, length, [("G1", "particle shear modulus"),
                                               ("nu1", "particle Poisson ratio"),
                                               ("G2", "binder shear modulus")]),
        "compliance C = delta_x/P_x (delta_x: one particle's centroid relative to the mid-plane)",
        *_rows([
            ("closed form, best estimate C1x + C2x, eq. (43)", _g(c["best"]) + comp),
            ("  lower bound b2 C1x + C2x, eq. (41)", _g(c["lower"]) + comp),
            ("  upper bound C1x + 2 b1/(2 - nu1) C2x, eq. (35)", _g(c["upper"]) + comp),
            ("  binder part C1x, eq. (21) (rigid particle)", _g(c["binder"]) + comp),
            ("  particle part C2x, eq. (25) (rigid binder)", _g(c["particle"]) + comp),
            (f"accurate solution, {i['model']} model", _g(acc["compliance"]) + comp),
        ]),
        f"    ({TANGENTIAL_MODELS[i['model']]})",
        *_accurate_lines(acc),
        *_fast_rows(law, "vector model", comp),
        "spring between particle centres, k = 1/(2 C) (centre-to-centre displacement 2 delta_x)",
        *_rows([("from the accurate solution", _g(k["accurate"]) + stiff),
                ("from eq. (43)", _g(k["closed_form_best"]) + stiff)]),
    ]
    return "\n".join(lines) + "\n"
