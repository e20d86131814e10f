"""Meshes of the joint for :mod:`bindercontact.fem.normal`, and their resolution.

The geometry and the grading are described in :mod:`bindercontact.fem.normal`: the binder
0 <= r <= a, 0 <= z <= h(r) (eq. 1) and the particle, a quarter-disk of radius L
standing in for the half-space, meshed by gmsh with quadratic triangles whose size
grows linearly with the distance from the binder's edge at the bond, (a, h(a)).
All lengths in units of a.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from bindercontact._checks import in_range, integer


# -------------------------------------------------------------- resolution ----
@dataclass(frozen=True)
class Resolution:
    """Mesh parameters, all lengths in units of a.

    ``grading``: element size over distance from the binder's edge at the bond
    (0.18 gives 3e-5 to 4e-5 relative error in the compliance, 0.35 about 4e-4).
    ``h_min``: smallest element size, at that edge. ``n_layer``: elements across the
    binder's thickness at least (size cap h0/n_layer in the binder). ``L``: radius of
    the particle domain standing in for the half-space.
    """

    grading: float = 0.18
    h_min: float = 1e-6
    n_layer: int = 2
    L: float = 1000.0

    def __post_init__(self):
        in_range("grading", self.grading, 0.0, 1.0, lo_open=True, hi_open=False)
        in_range("h_min", self.h_min, 0.0, 1e-2, lo_open=True, hi_open=False)
        in_range("L", self.L, 10.0, 1e6, hi_open=False)
        object.__setattr__(self, "n_layer", integer("n_layer", self.n_layer, 1, 64))


def coarser(res: Resolution) -> Resolution:
    """The resolution of the two-mesh error estimate: grading * sqrt(2) (at most 1), the rest as ``res``."""
    return replace(res, grading=min(1.0, res.grading * np.sqrt(2.0)))


def single_value(name: str, x, arrays_face: str) -> float:
    """A validated array that must hold a single value (one joint a solve); ``arrays_face``
    names the function that takes arrays."""
    if np.size(x) != 1:
        raise ValueError(f"{name} has shape {np.shape(x)} (allowed: scalars; use {arrays_face}() for arrays)")
    return float(np.reshape(x, ()))


def resolution_from(**resolution) -> Resolution:
    """A :class:`Resolution` from keywords, naming any unknown key."""
    allowed = [f.name for f in fields(Resolution)]
    unknown = sorted(set(resolution) - set(allowed))
    if unknown:
        raise ValueError(f"unknown resolution key(s) {unknown} (allowed: {', '.join(allowed)})")
    return Resolution(**resolution)


# ---------------------------------------------------------- supported range ---
#: h0/a where the FEM serves: below it the binder's elements (size h0/n_layer) make one
#: solve cost more than 4 s (2 s at 2e-3, 4 s at 1e-3 with the estimate's second mesh;
#: 11 s at 5e-4, 50 s at 2e-4); above it the two-mesh estimate no longer covers the
#: error (h0/a = 5: estimate 8.4e-5, change to a finer mesh 3.8e-5; 30: 4.6e-5 against
#: 5.6e-4). Measured at E1/M2 = 10, nu1 = 0.2, nu2 = 0.3, d = 0.25, normal problem.
H0_RANGE = (1e-3, 5.0)

#: G1/G2 (particle over binder shear modulus) where the FEM serves; a rigid particle
#: (G1 = inf) is solved without the particle. Above 1e6 round-off in the solve grows
#: past the two-mesh estimate (normal, h0/a = 0.1: at E1/M2 = 1e7 the compliance is off the
#: rigid-particle limit by 9.9e-6 with an estimate of 9.1e-6; at 1e10, 2.3e-3; at 1e12,
#: 0.79 with an estimate of 0.39); at 1e6 normal and tangential agree with the rigid
#: limit plus the particle part to 1e-6. Below 1e-9 the soft particle's results drift
#: (tangential: 4e-6 from 1e-6 to 1e-9, 3.5e-5 at 1e-10).
STIFFNESS_RANGE = (1e-9, 1e6)


def supported(h0_over_a, G1_over_G2) -> np.ndarray:
    """Elementwise: the joint is in the FEM's supported range (see :func:`check_supported`)."""
    h, g = np.asarray(h0_over_a, float), np.asarray(G1_over_G2, float)
    return ((H0_RANGE[0] <= h) & (h <= H0_RANGE[1])
            & (np.isposinf(g) | ((STIFFNESS_RANGE[0] <= g) & (g <= STIFFNESS_RANGE[1]))))


def range_text() -> str:
    """The supported range, for messages."""
    return f"h0/a in [{H0_RANGE[0]:g}, {H0_RANGE[1]:g}], G1/G2 in [{STIFFNESS_RANGE[0]:g}, {STIFFNESS_RANGE[1]:g}]"


def check_supported(h0_over_a: float, G1_over_G2: float, stiffness_label: str) -> None:
    """Raise ValueError unless the joint is in the FEM's supported range (:data:`H0_RANGE`,
    :data:`STIFFNESS_RANGE`, or a rigid particle); ``stiffness_label`` names the ratio
    as the caller's inputs give it (for instance E1/G2; empty: G1/G2 itself)."""
    lo, hi = H0_RANGE
    if not (lo <= h0_over_a <= hi):
        raise ValueError(f"h0/a={h0_over_a!r} is outside the FEM's supported range (allowed: h0/a in "
                         f"[{lo:g}, {hi:g}], where its error estimate was verified and a solve takes "
                         "at most a few seconds)")
    lo, hi = STIFFNESS_RANGE
    if not (np.isposinf(G1_over_G2) or lo <= G1_over_G2 <= hi):
        prefix = f"{stiffness_label}: " if stiffness_label else ""
        raise ValueError(f"{prefix}particle over binder shear modulus G1/G2={G1_over_G2!r} is "
                         f"outside the FEM's supported range (allowed: G1/G2 in [{lo:g}, {hi:g}], where "
                         "its error estimate was verified, or inf for a rigid particle)")


# -------------------------------------------------------------------- mesh -----
@dataclass
class JointMesh:
    """A meshed joint (units of a): the skfem mesh, the material of each element, the
    facets of each named boundary, and the height of the particle's free plane."""

    mesh: object  # skfem.MeshTri2
    material: np.ndarray  # "binder"/"particle" per element
    boundaries: dict  # name -> facet indices
    z_surface: float  # height of the particle's free plane (load point of the far field)


#: The packages of FEM (the ``fem`` extra), by import name and distribution name.
PACKAGES = {"gmsh": "gmsh", "skfem": "scikit-fem"}


def require_packages() -> None:
    """Raise ModuleNotFoundError naming the ``fem`` extra if gmsh or scikit-fem is not installed."""
    import importlib.util

    missing = [dist for name, dist in PACKAGES.items() if importlib.util.find_spec(name) is None]
    if missing:
        raise ModuleNotFoundError(f"FEM needs {' and '.join(missing)}, not installed: pip install "
                                  "'bindercontact[fem]' (the contact law without FEM needs numpy and scipy only)")


def build_mesh(h0: float, d: float, res: Resolution, binder: bool, particle: bool) -> JointMesh:
    """Mesh the joint (units of a) with gmsh: quadratic triangles, graded to (1, h(1)).

    ``binder``: include the binder layer (else the particle alone, for a punch);
    ``particle``: include the particle (else the binder alone, rigid particle).
    """
    import gmsh

    own = not gmsh.isInitialized()
    if own:
        gmsh.initialize(interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.model.add("bindercontact-joint")
        geo = gmsh.model.geo
        zs = h0 * (1.0 + d) if binder else 0.0
        corner = geo.addPoint(1.0, zs, 0.0)
        on_axis = geo.addPoint(0.0, h0 if binder else 0.0, 0.0)
        curves, surfaces = {}, {}
        if binder and d > 0:
            # the parabola h(r) is exactly the quadratic Bezier curve with this control point
            interface = geo.addBezier([on_axis, geo.addPoint(0.5, h0, 0.0), corner])
        else:
            interface = geo.addLine(on_axis, corner)
        curves["interface"] = interface
        if binder:
            base0, base1 = geo.addPoint(0.0, 0.0, 0.0), geo.addPoint(1.0, 0.0, 0.0)
            curves["base"] = geo.addLine(base0, base1)
            curves["edge"] = geo.addLine(base1, corner)
            curves["axis_binder"] = geo.addLine(on_axis, base0)
            loop = geo.addCurveLoop([curves["base"], curves["edge"], -interface, curves["axis_binder"]])
            surfaces["binder"] = geo.addPlaneSurface([loop])
        if particle:
            far = geo.addPoint(res.L, zs, 0.0)
            top = geo.addPoint(0.0, zs + res.L, 0.0)
            centre = on_axis if not binder else geo.addPoint(0.0, zs, 0.0)
            curves["free"] = geo.addLine(corner, far)
            curves["arc"] = geo.addCircleArc(far, centre, top)
            curves["axis_particle"] = geo.addLine(top, on_axis)
            loop = geo.addCurveLoop([interface, curves["free"], curves["arc"], curves["axis_particle"]])
            surfaces["particle"] = geo.addPlaneSurface([loop])
        geo.synchronize()

        field = gmsh.model.mesh.field
        graded = field.add("MathEval")
        h_min, grading, zs_ = (f"{float(v):.17g}" for v in (res.h_min, res.grading, zs))
        field.setString(graded, "F", f"Max({h_min}, {grading}*Sqrt((x-1)^2+(y-{zs_})^2))")
        size_fields = [graded]
        if binder:
            layer = field.add("Constant")
            field.setNumber(layer, "VIn", float(h0 / res.n_layer))
            field.setNumber(layer, "VOut", 1e22)
            field.setNumbers(layer, "SurfacesList", [surfaces["binder"]])
            size_fields.append(layer)
        smallest = field.add("Min")
        field.setNumbers(smallest, "FieldsList", size_fields)
        field.setAsBackgroundMesh(smallest)
        for option in ("MeshSizeExtendFromBoundary", "MeshSizeFromPoints", "MeshSizeFromCurvature"):
            gmsh.option.setNumber(f"Mesh.{option}", 0)
        gmsh.option.setNumber("Mesh.Algorithm", 6)
        gmsh.model.mesh.generate(2)
        gmsh.model.mesh.setOrder(2)

        tags, xyz, _ = gmsh.model.mesh.getNodes()
        index = np.empty(int(tags.max()) + 1, dtype=np.int64)
        index[tags.astype(np.int64)] = np.arange(len(tags))
        points = xyz.reshape(-1, 3)[:, :2].T.copy()
        triangles, material = [], []
        for name, surface in surfaces.items():
            _, _, nodes = gmsh.model.mesh.getElements(2, surface)
            t = index[nodes[0].astype(np.int64)].reshape(-1, 6).T
            triangles.append(t)
            material.append(np.full(t.shape[1], name))
        lines = {}
        for name, curve in curves.items():
            _, _, nodes = gmsh.model.mesh.getElements(1, curve)
            lines[name] = index[nodes[0].astype(np.int64)].reshape(-1, 3).T[:2]
        gmsh.model.remove()
    finally:
        if own:
            gmsh.finalize()
    return _assemble_mesh(points, np.hstack(triangles), np.concatenate(material), lines, zs)


def _assemble_mesh(points, t, material, lines, zs) -> JointMesh:
    """skfem MeshTri2 from gmsh's 6-node triangles; boundaries from gmsh's curves."""
    from skfem import MeshTri2

    x0, x1, x2 = points[:, t[0]], points[:, t[1]], points[:, t[2]]
    clockwise = (x1[0] - x0[0]) * (x2[1] - x0[1]) - (x1[1] - x0[1]) * (x2[0] - x0[0]) < 0
    t[:, clockwise] = t[[1, 0, 2, 3, 5, 4]][:, clockwise]  # swap vertices 0, 1 and edge nodes
    vertices = np.unique(t[:3])  # skfem numbers the vertices in this order
    renumber = np.full(points.shape[1], -1, dtype=np.int64)
    renumber[vertices] = np.arange(len(vertices))
    mesh = MeshTri2(points, t)
    n = np.int64(len(vertices))
    facets = mesh.facets.astype(np.int64)
    keys = np.minimum(facets[0], facets[1]) * n + np.maximum(facets[0], facets[1])
    order = np.argsort(keys)
    boundaries = {}
    for name, ends in lines.items():
        a, b = renumber[ends[0]], renumber[ends[1]]
        k = np.minimum(a, b) * n + np.maximum(a, b)
        pos = np.searchsorted(keys[order], k)
        if not np.array_equal(keys[order][pos], k):
            raise RuntimeError(f"gmsh curve {name!r} does not match the mesh's facets")
        boundaries[name] = order[pos]
    return JointMesh(mesh, material, boundaries, zs)


@dataclass
class MaterialSystem:
    """A meshed geometry with its material-independent stiffness parts (units of a):
    ``parts[material] = (S, B)``, the shear and volumetric stiffness matrices of that
    material's elements, so that K = sum over materials of 2 G S + lambda B."""

    mesh: JointMesh
    element: object
    basis: object
    parts: dict


def assemble_material_system(mesh: JointMesh, element, forms) -> MaterialSystem:
    """Assemble ``forms = (shear, volumetric)`` (skfem bilinear forms) per material of ``mesh``."""
    from skfem import Basis, asm

    shear, volumetric = forms
    basis = Basis(mesh.mesh, element, intorder=4)
    parts = {}
    for name in np.unique(mesh.material):
        sub = Basis(mesh.mesh, element, intorder=4, elements=np.nonzero(mesh.material == name)[0])
        parts[str(name)] = (asm(shear, sub).tocsr(), asm(volumetric, sub).tocsr())
    return MaterialSystem(mesh, element, basis, parts)
