"""The tangential derivation (12)-(37) checked: Cerruti, Mindlin, f_x of (29), (33)-(35), (37)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from bindercontact import cerruti
from bindercontact import closed_form as cf
from bindercontact._checks import as_float_array, in_range, poisson_ratio, shape_parameter
from bindercontact.quadrature import gauss_legendre
from bindercontact.reduced import tangential as T
from bindercontact.replication.stages.tangential.common import C_UNITS, F_UNITS, MODELS, ONE, solve
from bindercontact.replication.sweeps import coords as _coords


def fx_direct(rho, phi, nu, d, n_angle: int) -> np.ndarray:
    r"""f_x(rho, phi, nu) of eq. (29) with the weight 1/h(r), in units a/h0, by 2D quadrature.

    f_x = ∫∫_disk F/h dA, F = [(1 - nu) + nu cos^2 alpha]/xi the kernel of (13). In
    polar coordinates (s, beta) about the field point, F dA = [(1 - nu) + nu cos^2
    beta] ds dbeta, and the s-integral of 1/h is elementary (an arctangent); the
    beta-integral is periodic and analytic (trapezoidal rule). Independent of the
    ring kernels. ``rho`` in [0, 1) (units a), ``phi`` in radians; ``nu`` and ``d``
    scalars; ``n_angle`` points of the trapezoidal rule in beta.
    """
    rho = in_range("rho", rho, 0.0, 1.0)
    d = float(shape_parameter(d))
    nu = float(poisson_ratio("nu", nu))
    rho, phi = np.broadcast_arrays(rho, as_float_array("phi", phi))
    beta = 2.0 * np.pi * np.arange(n_angle) / n_angle
    b = rho[..., None] * np.cos(beta - phi[..., None])
    c0 = (rho[..., None] * np.sin(beta - phi[..., None])) ** 2
    R = -b + np.sqrt(1.0 - c0)
    if d == 0.0:
        inner = R
    else:
        g = 1.0 + d * c0
        inner = np.arctan(np.sqrt(d) * R * np.sqrt(g) / (g + d * b * (R + b))) / np.sqrt(d * g)
    return np.sum(((1.0 - nu) + nu * np.cos(beta) ** 2) * inner, axis=-1) * (2.0 * np.pi / n_angle)


def _ring_moment(sol: T.TangentialSolution, kind: str, m: int, weight) -> np.ndarray:
    """∫_0^1 K(x_i, r) weight(r) r dr at the nodes of a solution (a = 1), K = L_m or T_m."""
    key = T.make_resolution(**sol.diagnostics.resolution).mesh_key
    return 2.0 * np.pi * T.operator_matrix(key, kind, m) @ weight(sol.mesh.nodes)


def _punch_moment(sol: T.TangentialSolution, h0: float, d: float) -> float:
    """∫_0^1 q_0(r) r h(r) (1 - r^2)^(-1/2) dr: r = sin(beta), Gauss per panel in beta."""
    edges = np.arcsin(np.clip(sol.mesh.edges, 0.0, 1.0))
    x, w = gauss_legendre(sol.mesh.order + 6)
    beta = (edges[:-1, None] + np.diff(edges)[:, None] * x).ravel()
    wb = (np.diff(edges)[:, None] * w).ravel()
    r = np.sin(beta)
    return float(np.sum(wb * sol.modal_traction(r)[0] * r * h0 * (1.0 + d * r**2)))


def derivation_dataset(stiffness_ratio: float, h0_over_a: float, d, nu1: float, rho_points, phi_points, nu_points,
                       resolution: dict, hemisphere_radii, mindlin_r, n_angle: int) -> xr.Dataset:
    """Numbers behind the derivation claims: Cerruti's prefactor, Mindlin, (28)–(29), (33)–(35), (37).

    The solved traction is that of the scalar model (12) at ``stiffness_ratio`` = G1/G2 (and the
    vector model for (37)), per unit force, at the solver's ``resolution``. Cerruti's
    full solution is checked by the force balance on hemispheres of
    ``hemisphere_radii`` about the point force, Mindlin's traction at ``mindlin_r``
    (units a), both at each Poisson ratio of ``nu_points``; f_x of (29) by
    :func:`fx_direct` (``n_angle`` points) on the (``rho_points``, ``phi_points``) grid.
    Units a = 1, G2 = 1.
    """
    ratio, h0, res = stiffness_ratio, float(h0_over_a), dict(resolution)
    d = np.asarray(d, dtype=float)
    rho = np.asarray(rho_points, dtype=float)
    phi = np.asarray(phi_points, dtype=float)
    nus = np.asarray(nu_points, dtype=float)
    radii = np.asarray(hemisphere_radii, dtype=float)
    resid = np.array([[np.abs(cerruti.hemisphere_resultant(R, 1.0, n, 1.0, 0.0)).max() for R in radii] for n in nus])
    r_probe = np.asarray(mindlin_r, dtype=float)
    mind = np.array([cerruti.mindlin_displacement_modes(r_probe, n) for n in nus])  # (nu, 2, r)
    mind_dev = np.abs(mind[:, 0] / ((2.0 - nus[:, None]) / 8.0) - 1.0).max(axis=1)
    mind_y = (np.abs(mind[:, 1]) / mind[:, 0]).max(axis=1)
    # f_x on (d, nu, rho, phi)
    fx = np.array([[fx_direct(rho[:, None], phi[None, :], n, dd, n_angle) for n in nus] for dd in d])
    f27 = np.array([cf.f_profile(rho, dd) for dd in d])  # (d, rho)

    forms28 = ["with 1/h (corrected)", "as printed (29)"]
    forms37 = ["C2x P_x (corrected)", "C2x P_z as printed (P_z = 0)"]
    r28 = np.empty((d.size, 2))
    r37 = np.empty((len(MODELS), d.size, 2))
    cheb = np.empty((d.size, 6))
    C2 = float(cf.particle_compliance_tangential(ratio, nu1, a=1.0))
    for i, dd in enumerate(d):
        X = float(cf.X(dd))
        C1 = float(cf.binder_compliance_tangential(1.0, h0, dd, a=1.0))
        pre = 4.0 * C2 * h0 / (np.pi**2 * X * (2.0 - nu1))
        for m, model in enumerate(MODELS):
            sol = solve(ratio, nu1, h0, dd, model, res)
            first = C1 * np.pi * X / h0 * _punch_moment(sol, h0, dd)
            r37[m, i] = (first + C2) / sol.compliance - 1.0, first / sol.compliance - 1.0
            if model != "scalar":
                continue
            wx = sol.weights * sol.r
            q0 = sol.traction[0]
            q1 = sol.traction[1] if sol.traction.shape[0] > 1 else np.zeros_like(q0)
            for k, weight in enumerate((lambda x: 1.0 / (h0 * (1.0 + dd * x**2)), lambda x: np.ones_like(x))):
                f0 = (1 - nu1 / 2) * _ring_moment(sol, "L", 0, weight)
                f2 = (nu1 / 2) * _ring_moment(sol, "T", 0, weight)
                rhs = C1 + pre * (2.0 * np.pi * wx @ (f0 * q0) + np.pi * wx @ (f2 * q1))
                r28[i, k] = rhs / sol.compliance - 1.0
            f = _ring_moment(sol, "L", 0, lambda x: 1.0 / (h0 * (1.0 + dd * x**2)))  # f_x(rho, phi, 0) = f(rho)
            If = 2.0 * np.pi * wx @ (f * q0)
            H_f = h0 * np.sum(sol.weights * f)  # (h0/a^2) ∫_0^a f drho
            b1 = 2.0 * H_f / (np.pi**2 * X)
            cheb[i] = (sol.compliance, C1 + pre * If, C1 + 2.0 * np.pi * pre * If,
                       C1 + 2.0 * b1 / (2.0 - nu1) * C2, C1 + 2.0 * np.pi * 2.0 * b1 / (2.0 - nu1) * C2,
                       H_f / float(cf.H(dd, "integral")) - 1.0)

    data = {
        "cerruti_residual": (("nu_point", "radius"), resid,
                             {**ONE, "long_name": "|force on hemisphere + point force| / |point force|"}),
        "mindlin_ux_dev": ("nu_point", mind_dev, {**ONE, "long_name": "max |U0/C2x - 1| of Mindlin's traction"}),
        "mindlin_uy": ("nu_point", mind_y, {**ONE, "long_name": "max |U2|/U0 of Mindlin's traction"}),
        "fx": (("d", "nu_point", "rho", "phi"), fx,
               {**F_UNITS, "long_name": "f_x(rho, phi, nu) of (29) with 1/h, by 2D quadrature"}),
        "f27": (("d", "rho"), f27, {**F_UNITS, "long_name": "f(rho) of eq. (27) (closed_form.f_profile)"}),
        "eq28_residual": (("d", "form28"), r28,
                          {**ONE, "long_name": "right side of (28) / delta_x - 1 with the solved scalar traction"}),
        "eq37_residual": (("model", "d", "form37"), r37,
                          {**ONE, "long_name": "right side of (37) / delta_x - 1 with the solved traction"}),
        "delta": ("d", cheb[:, 0], {**C_UNITS, "long_name": "delta_x per unit P_x (scalar model)"}),
        "C1x": ("d", cf.binder_compliance_tangential(1.0, h0, d, a=1.0), {**C_UNITS, "long_name": "C1x, eq. (21)"}),
        "bound34_consistent": ("d", cheb[:, 1], {**C_UNITS, "long_name": "(34) with coefficient 4/(pi^2)"}),
        "bound34_printed": ("d", cheb[:, 2], {**C_UNITS, "long_name": "(34) with the printed 8/pi"}),
        "bound35": ("d", cheb[:, 3], {**C_UNITS, "long_name": "Chebyshev on (34) with 4/pi^2: eq. (35)"}),
        "bound35_from_printed": ("d", cheb[:, 4], {**C_UNITS, "long_name": "Chebyshev on (34) with 8/pi"}),
        "H_from_f_dev": ("d", cheb[:, 5], {**ONE, "long_name": "(h0/a^2)∫f drho / H(d) - 1"}),
    }
    coords = _coords(d=(d, "shape parameter d of eq. (1)"), nu_point=(nus, "Poisson ratio nu"),
                     radius=(radii, "hemisphere radius (point force at its centre)", "length"),
                     rho=(rho, "field radius rho/a", "a"), phi=(phi, "field angle phi", "rad"),
                     form28=(forms28, "form of f_x in (28)"), form37=(forms37, "last term of (37)"),
                     model=(MODELS, "tangential model"))
    attrs = {"title": "The tangential derivation (12)-(37) checked", "ratio": float(ratio),
             "h0_over_a": h0, "nu1": float(nu1), "units_note": "a = 1, G2 = 1"}
    return xr.Dataset(data, coords=coords, attrs=attrs)
