"""Text output of ``bindercontact normal|tangential --nu2 NU2 --rtol RTOL``: the model the
contact law chose (:mod:`bindercontact.chooser`), its bound against the tolerance and the
bounds of the cheaper models that failed it. Bounds are relative errors against full
elasticity (numerical plus modelling error); compliances and stiffnesses in the units
of the inputs (SI: m/N, N/m).
"""

from __future__ import annotations

from bindercontact.chooser import MODELS

#: What each model is, for the text output.
DESCRIPTIONS = {
    "closed_form": "paper's closed form C1 + C2, eq. (42)/(43)",
    "corrected": "corrected closed form",
    "interpolated": "reduced model (7)/(10)-(14), interpolated",
    "layer_interpolated": "edge-aware binder model, tabulated at closed-form cost",
    "layer": "edge-aware binder model (free edge, interface shear)",
    "fem": "full elasticity by finite elements",
}


def _bound(x) -> str:
    return "unknown (outside the layer model's validated box)" if x is None else f"{100 * x:.3g} %"


def format_chosen(law: dict, units: str, labels: dict) -> str:
    """The text report of one chosen law (``law``: :meth:`ChosenLaw.as_dict` plus ``command``;
    ``labels``: the unit labels of ``units``)."""
    rtol, model = law["rtol"], law["model"]
    lines = [f"{law['command']} contact law, cheapest model meeting rtol = {rtol:g} (relative error bound "
             "against full elasticity)",
             f"served by: {model} ({DESCRIPTIONS[model]})",
             f"  its bound {_bound(law['error'])} <= rtol {100 * rtol:.3g} %",
             f"  compliance C = delta/P (delta: one particle's centroid to the mid-plane)  "
             f"{law['compliance']:.6g} {labels['compliance']}",
             f"  spring between particle centres, k = 1/(2 C)  {law['stiffness']:.6g} {labels['stiffness']}"]
    cheaper = MODELS[:MODELS.index(model)]
    if cheaper:
        lines.append("cheaper models, not served (bound > rtol or unknown):")
        lines += [f"  {m:<18} {_bound(law['bounds'].get(m))}" for m in cheaper]
    lines.append(f"note: {law['note']}")
    return "\n".join(lines) + "\n"
