"""The dvorkin stage: Dvorkin's contact-cement law, as coded by rockphypy and open_petro_elastic,
against the exact touching-grain model (:mod:`bindercontact.reduced.spheres`), and the film-to-touching sweep.

Both libraries are called as they are: ``rockphypy.GM.contactcement`` gives K_dry, G_dry
of a pack from the moduli and the porosity, and the factors are recovered from them,
Ŝn = 6 K/(C_n (1 - phi_c) M_c), Ŝτ = 20 (G - 3K/5)/(3 C_n (1 - phi_c) G_c);
``open_petro_elastic``'s ``normal_stiffness``/``shear_stiffness`` give them directly and
``contact_cement`` the moduli. The conversion to a contact compliance is
:mod:`bindercontact.grains.dvorkin`'s (1/C_z = 2 pi R M_c Ŝn, 1/C_x = 2 pi R G_c Ŝτ). Moduli in
GPa, lengths in units of R, compliances in 1/(GPa R). The verification of the solver
itself is :mod:`bindercontact.replication.stages.dvorkin.verification`.
"""

from __future__ import annotations

import importlib

import numpy as np
import xarray as xr
from open_petro_elastic.material import Material
from open_petro_elastic.material.sandstone import contact_cement, hertz_mindlin
from rockphypy import GM

from bindercontact import closed_form as cf
from bindercontact.grains import dvorkin as D
from bindercontact.reduced import normal, spheres, tangential
from bindercontact.replication import claims
from bindercontact.replication.sweeps import coords, ratio_grid

FIT = importlib.import_module("open_petro_elastic.material.sandstone.contact_cement")
PROBLEMS = ["normal", "tangential"]
LIBRARIES = ["rockphypy", "open_petro_elastic"]
#: The tolerances of the accuracy table (relative error of the fit against the exact model).
TOLERANCES = (0.01, 0.05)


def poisson(K, G):
    """Poisson's ratio from bulk and shear moduli."""
    return (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G))


def porosity_for_alpha(alpha, critical_porosity):
    """The porosity whose cement radius is ``alpha`` in scheme 2, alpha = sqrt(2 (phic - phi)/(3 (1 - phic)))."""
    return critical_porosity - 1.5 * alpha**2 * (1.0 - critical_porosity)


def alpha_scheme1(porosity, critical_porosity, coordination):
    """The cement radius of scheme 1 (cement at the contacts), 2 [(phic - phi)/(3 C_n (1 - phic))]^(1/4)."""
    return 2.0 * ((critical_porosity - porosity) / (3.0 * coordination * (1.0 - critical_porosity))) ** 0.25


def cement_for_lambda_n(Lambda_n, G0, nu0, nu_c):
    """(K_c, G_c) of a cement of Poisson ratio nu_c with the given Λn on grains (G0, nu0)."""
    Gc = np.pi * G0 * Lambda_n * (1.0 - 2.0 * nu_c) / (2.0 * (1.0 - nu0) * (1.0 - nu_c))
    return 2.0 * Gc * (1.0 + nu_c) / (3.0 * (1.0 - 2.0 * nu_c)), Gc


def rockphypy_factors(K0, G0, Kc, Gc, alpha, critical_porosity, coordination, scheme=2):
    """(Ŝn, Ŝτ, K_dry, G_dry) from ``rockphypy.GM.contactcement`` with ``scheme`` at the porosity
    that gives the cement radius ``alpha`` in scheme 2 (so scheme 1 shows what the scheme changes)."""
    phi = porosity_for_alpha(alpha, critical_porosity)
    K, G = GM.contactcement(K0, G0, Kc, Gc, phi, critical_porosity, coordination, scheme)
    share = coordination * (1.0 - critical_porosity)
    return 6.0 * K / (share * (Kc + 4.0 * Gc / 3.0)), 20.0 * (G - 0.6 * K) / (3.0 * share * Gc), K, G


def factors_dataset(grain, cements, critical_porosity, coordination, lambdas, alphas, sweep_cement_nu,
                    pressures) -> xr.Dataset:
    """The (Λ, α) map of Ŝn, Ŝτ (fits of both libraries, exact, rigid bond), the cement scenes, the pack check.

    ``grain``/``cements``: ``{K, G}`` in GPa; the map's library calls use a cement of Poisson
    ratio ``sweep_cement_nu`` scaled to each Λ; ``lambdas``, ``alphas``: grids (list or
    ``{lo, hi, n}``, log-spaced); ``pressures``: MPa, for the Hertz–Mindlin check.
    """
    K0, G0 = float(grain["K"]), float(grain["G"])
    nu0, E0 = poisson(K0, G0), 2.0 * G0 * (1.0 + poisson(K0, G0))
    phic, n = float(critical_porosity), float(coordination)
    lam, alpha = ratio_grid(lambdas), ratio_grid(alphas)
    largest = np.sqrt(2.0 * phic / (3.0 * (1.0 - phic)))
    if alpha.max() > largest:
        raise ValueError(f"alphas: alpha={float(alpha.max())!r} needs a negative porosity in scheme 2 "
                         f"(allowed: alpha <= sqrt(2 phi_c/(3 (1 - phi_c))) = {largest:.4g})")
    L, A = lam[:, None], alpha[None, :]
    Sn, Sn_err = D.exact_normal_factor(L, A)
    Sn_par, _ = D.exact_normal_factor(L, A, "parabolic")
    St, St_err = D.exact_shear_factor(L, A, nu0)
    Kn, Gn = cement_for_lambda_n(L, G0, nu0, sweep_cement_nu)
    Gt = np.pi * G0 * L
    Kt = 2.0 * Gt * (1.0 + sweep_cement_nu) / (3.0 * (1.0 - 2.0 * sweep_cement_nu))
    Sn_lib = np.stack([rockphypy_factors(K0, G0, Kn, Gn, A, phic, n)[0],
                       FIT.normal_stiffness(nu0, sweep_cement_nu, Gn, G0, A)])
    St_lib = np.stack([rockphypy_factors(K0, G0, Kt, Gt, A, phic, n)[1], FIT.shear_stiffness(Gt, G0, nu0, A)])
    names = list(cements)
    scene = {k: [] for k in ("Ln", "Lt", "nuc", "Sn", "St", "Sn_fit", "Sn_Mc", "St_fit", "K", "G", "K_rpp", "G_rpp",
                             "K_ope", "G_ope", "K_conv", "G_conv")}
    for name in names:
        Kc, Gc = float(cements[name]["K"]), float(cements[name]["G"])
        nuc, Mc = poisson(Kc, Gc), Kc + 4.0 * Gc / 3.0
        Cz, Cx = (np.array([law(M1, nu0, M2, R=1.0, a=a) for a in alpha])
                  for law, M1, M2 in ((spheres.normal_compliance, E0, Mc), (spheres.tangential_compliance, G0, Gc)))
        Sn_fit, St_fit = FIT.normal_stiffness(nu0, nuc, Gc, G0, alpha), FIT.shear_stiffness(Gc, G0, nu0, alpha)
        lib = [rockphypy_factors(K0, G0, Kc, Gc, alpha, phic, n, scheme)[2:] for scheme in (1, 2)]
        ope = contact_cement(Material(bulk_modulus=Kc, shear_modulus=Gc, density=1.0),
                             Material(bulk_modulus=K0, shear_modulus=G0, density=1.0),
                             porosity_for_alpha(alpha, phic), phic, 1.0, n)
        conv = D.pack_moduli(D.normal_compliance_from_factor(Sn_fit, 1.0, Mc),
                             D.shear_compliance_from_factor(St_fit, 1.0, Gc), 1.0, n, phic)
        Sn_Mc = FIT.normal_stiffness(nu0, 0.0, 0.5 * Mc, G0, alpha)  # another cement with the same M_c
        for key, value in zip(scene, (D.normal_lambda(E0, nu0, Mc), D.shear_lambda(G0, Gc), nuc,
                                      D.normal_factor(Cz, 1.0, Mc), D.shear_factor(Cx, 1.0, Gc), Sn_fit, Sn_Mc, St_fit,
                                      *D.pack_moduli(Cz, Cx, 1.0, n, phic), [v[0] for v in lib], [v[1] for v in lib],
                                      ope.bulk_modulus, ope.shear_modulus, *conv)):
            scene[key].append(np.asarray(value, dtype=float))
    scene = {k: np.stack(v) for k, v in scene.items()}
    hm = _hertz_mindlin_check(K0, G0, phic, n, np.asarray(pressures, float))
    one, gpa = {"units": "1"}, {"units": "GPa"}
    ma, sa = ("Lambda", "alpha"), ("cement", "alpha")
    return xr.Dataset(
        {
            "Sn_exact": (ma, Sn, {**one, "long_name": "Sn of the exact touching-grain model (sphere gap)"}),
            "Sn_exact_error": (ma, Sn_err, {**one, "long_name": "relative error estimate of Sn_exact"}),
            "Sn_parabolic": (ma, Sn_par, {**one, "long_name": "Sn of the exact model, parabolic gap"}),
            "Sn_rigid": (ma, D.rigid_bond_normal_factor(L, A),
                         {**one, "long_name": "rigid-bond Sn = 2 alpha/(pi^2 Lambda_n)"}),
            "Sn_fit": (("library", *ma), Sn_lib, {**one, "long_name": "Dvorkin's Sn as coded (Lambda = Lambda_n)"}),
            "St_exact": (ma, St, {**one, "long_name": "St of the exact touching-grain model (vector, sphere gap)"}),
            "St_exact_error": (ma, St_err, {**one, "long_name": "relative error estimate of St_exact"}),
            "St_rigid": (ma, D.rigid_bond_shear_factor(L, A, nu0),
                         {**one, "long_name": "rigid-bond St = 4 alpha/(pi^2 (2 - nu) Lambda_t)"}),
            "St_fit": (("library", *ma), St_lib, {**one, "long_name": "Dvorkin's St as coded (Lambda = Lambda_t)"}),
            "Lambda_n": ("cement", scene["Ln"], {**one, "long_name": "Lambda_n of the cement on the grain"}),
            "Lambda_t": ("cement", scene["Lt"], {**one, "long_name": "Lambda_t of the cement on the grain"}),
            "nu_cement": ("cement", scene["nuc"], {**one, "long_name": "cement Poisson ratio"}),
            "scene_Sn_exact": (sa, scene["Sn"], {**one, "long_name": "exact Sn of the scene"}),
            "scene_St_exact": (sa, scene["St"], {**one, "long_name": "exact St of the scene"}),
            "scene_Sn_fit": (sa, scene["Sn_fit"],
                             {**one, "long_name": "Dvorkin's Sn of the scene (open_petro_elastic)"}),
            "scene_Sn_same_Mc": (sa, scene["Sn_Mc"],
                                 {**one, "long_name": "Dvorkin's Sn for a cement of nu_c = 0 with the same M_c"}),
            "scene_St_fit": (sa, scene["St_fit"],
                             {**one, "long_name": "Dvorkin's St of the scene (open_petro_elastic)"}),
            "K_exact": (sa, scene["K"], {**gpa, "long_name": "pack K_dry from the exact per-contact compliance"}),
            "G_exact": (sa, scene["G"], {**gpa, "long_name": "pack G_dry from the exact per-contact compliances"}),
            "K_rockphypy": (("cement", "scheme", "alpha"), scene["K_rpp"],
                            {**gpa, "long_name": "rockphypy K_dry at the porosity of scheme 2"}),
            "G_rockphypy": (("cement", "scheme", "alpha"), scene["G_rpp"],
                            {**gpa, "long_name": "rockphypy G_dry at the porosity of scheme 2"}),
            "K_open_petro": (sa, scene["K_ope"], {**gpa, "long_name": "open_petro_elastic K_dry (scheme 2)"}),
            "G_open_petro": (sa, scene["G_ope"], {**gpa, "long_name": "open_petro_elastic G_dry (scheme 2)"}),
            "K_converted": (sa, scene["K_conv"],
                            {**gpa, "long_name": "pack K_dry from the fit's converted compliance"}),
            "G_converted": (sa, scene["G_conv"],
                            {**gpa, "long_name": "pack G_dry from the fit's converted compliances"}),
            "porosity": ("alpha", porosity_for_alpha(alpha, phic),
                         {**one, "long_name": "porosity giving the cement radius alpha (scheme 2)"}),
            "alpha_scheme1": ("alpha", alpha_scheme1(porosity_for_alpha(alpha, phic), phic, n),
                              {**one, "long_name": "cement radius of scheme 1 at that porosity"}),
            "hertz_mindlin_rel_diff": (("library", "modulus", "pressure"), hm,
                                       {**one, "long_name": "pack average of C2z, C2x / library Hertz-Mindlin - 1"}),
        },
        coords=coords(Lambda=(lam, "Lambda_n (Sn) or Lambda_t (St)"), alpha=(alpha, "cement radius a/R"),
                      library=(LIBRARIES, "library"), cement=(names, "cement"), scheme=([1, 2], "cement scheme"),
                      modulus=(["K", "G"], "modulus"), pressure=(np.asarray(pressures, float), "pressure", "MPa")),
        attrs={"title": "Dvorkin's stiffness factors against the exact touching-grain model", "grain_nu": nu0,
               "grain_E": E0, "critical_porosity": phic, "coordination": n},
    )


def _hertz_mindlin_check(K0, G0, phic, n, pressures):
    """|ours/library - 1| of K, G of a Hertz–Mindlin pack (no-slip), ours from C2z, C2x at the Hertz radius."""
    nu0 = poisson(K0, G0)
    a = D.hertz_contact_radius(pressures / 1000.0, 1.0, G0, nu0, n, phic)
    ours = np.stack(D.pack_moduli(cf.particle_compliance_normal(2 * G0 * (1 + nu0), nu0, a),
                                  cf.particle_compliance_tangential(G0, nu0, a), 1.0, n, phic))
    rpp = np.stack(GM.hertzmindlin(K0, G0, phic, n, pressures, 1.0))
    m = hertz_mindlin(Material(bulk_modulus=K0, shear_modulus=G0, density=1.0), phic, pressures / 1000.0, 1.0, n)
    return np.stack([ours / rpp - 1.0, ours / np.stack([m.bulk_modulus, m.shear_modulus]) - 1.0])


def touching_dataset(grain, cements, alpha, d) -> xr.Dataset:
    """From the paper's film (d < 1) through d -> inf to touching grains, per cement, normal and shear.

    R = 1, a = ``alpha``, h0 = a^2/(2 R d) on the ``d`` grid. Compliances in units of the
    rigid bond's (C2z, C2x): the sphere-gap and parabolic-gap solutions, eq. (7)'s solvers
    where d < 1, the closed forms C1 + C2 (C1 = h0 d/(pi a^2 M ln(1 + d)) for every d),
    the touching values (h0 = 0) and Dvorkin's (from the fit, via the conversion).
    """
    K0, G0 = float(grain["K"]), float(grain["G"])
    nu0 = poisson(K0, G0)
    E0, a, dd = 2.0 * G0 * (1.0 + nu0), float(alpha), ratio_grid(d)
    h0 = a * a / (2.0 * dd)
    names = list(cements)
    shape = (len(PROBLEMS), len(names))
    C = {k: np.full(shape + (dd.size,), np.nan) for k in ("sphere", "parabolic", "eq7", "C1")}
    touch = {k: np.empty(shape) for k in ("sphere", "parabolic", "dvorkin", "C2", "error")}
    for j, name in enumerate(names):
        Kc, Gc = float(cements[name]["K"]), float(cements[name]["G"])
        nuc, Mc = poisson(Kc, Gc), Kc + 4.0 * Gc / 3.0
        fits = (FIT.normal_stiffness(nu0, nuc, Gc, G0, a), FIT.shear_stiffness(Gc, G0, nu0, a))
        rows = ((spheres.normal_compliance_with_error, normal.compliance, E0, Mc,
                 cf.particle_compliance_normal(E0, nu0, a), D.normal_compliance_from_factor(fits[0], 1.0, Mc)),
                (spheres.tangential_compliance_with_error, tangential.compliance, G0, Gc,
                 cf.particle_compliance_tangential(G0, nu0, a), D.shear_compliance_from_factor(fits[1], 1.0, Gc)))
        for i, (law, eq7, M1, M2, C2, C_fit) in enumerate(rows):
            film = dd < 1.0
            C["sphere"][i, j] = law(M1, nu0, M2, R=1.0, a=a, h0=h0)[0] / C2
            C["parabolic"][i, j] = law(M1, nu0, M2, R=1.0, a=a, h0=h0, gap="parabolic")[0] / C2
            C["eq7"][i, j, film] = eq7(M1, nu0, M2, h0=h0[film], d=dd[film], a=a) / C2
            C["C1"][i, j] = spheres.rigid_particle_compliance(M2, 1.0, a, h0, "parabolic") / C2
            (cs, err), cp = law(M1, nu0, M2, R=1.0, a=a, h0=0.0), law(M1, nu0, M2, R=1.0, a=a, h0=0.0,
                                                                      gap="parabolic")[0]
            touch["sphere"][i, j], touch["parabolic"][i, j], touch["error"][i, j] = cs / C2, cp / C2, err
            touch["dvorkin"][i, j], touch["C2"][i, j] = C_fit / C2, C2
    one = {"units": "1"}
    dims, tdims = ("problem", "cement", "d"), ("problem", "cement")
    return xr.Dataset(
        {
            "C_sphere": (dims, C["sphere"], {**one, "long_name": "C/C2, sphere gap, exact model"}),
            "C_parabolic": (dims, C["parabolic"], {**one, "long_name": "C/C2, parabolic gap, exact model"}),
            "C_eq7": (dims, C["eq7"], {**one, "long_name": "C/C2 by eq. (7)'s solvers (d < 1), else NaN"}),
            "C1": (dims, C["C1"], {**one, "long_name": "C1/C2, the closed forms' binder term (parabolic)"}),
            "C_best": (dims, C["C1"] + 1.0, {**one, "long_name": "(C1 + C2)/C2, the best estimate (42), (43)"}),
            "C_touch": (tdims, touch["sphere"], {**one, "long_name": "C/C2 of touching grains (h0 = 0), sphere gap"}),
            "C_touch_parabolic": (tdims, touch["parabolic"],
                                  {**one, "long_name": "C/C2 of touching grains, parabolic"}),
            "C_touch_error": (tdims, touch["error"], {**one, "long_name": "relative error estimate of C_touch"}),
            "C_dvorkin": (tdims, touch["dvorkin"], {**one, "long_name": "C/C2 from Dvorkin's fit (touching)"}),
            "C2": (tdims, touch["C2"], {"units": "1/(GPa R)", "long_name": "rigid-bond compliance C2z or C2x"}),
            "binder_modulus": (tdims,
                               np.array([[float(cements[c]["K"]) + 4.0 * float(cements[c]["G"]) / 3.0 for c in names],
                                         [float(cements[c]["G"]) for c in names]]),
                               {"units": "GPa", "long_name": "E2 = M_c (normal) or G2 = G_c (shear)"}),
        },
        coords=coords(problem=(PROBLEMS, "problem"), cement=(names, "cement"), d=(dd, "d = a^2/(2 R h0)")),
        attrs={"title": "From the binder film to touching grains", "alpha": a, "grain_nu": nu0, "grain_E": E0},
    )


# ---------------------------------------------------------------- claims ----
def relative_error(ds: xr.Dataset, factor: str) -> xr.DataArray:
    """fit/exact - 1 of ``"Sn"`` or ``"St"`` over (Λ, α) (open_petro_elastic's fit; rockphypy's is the same)."""
    return ds[f"{factor}_fit"].sel(library="open_petro_elastic") / ds[f"{factor}_exact"] - 1.0


def runs(values, mask) -> list[list[float]]:
    """The contiguous runs of ``values`` where ``mask`` holds, as [first, last] pairs."""
    out, start = [], None
    for k, ok in enumerate(list(mask) + [False]):
        if ok and start is None:
            start = k
        elif not ok and start is not None:
            out.append([float(values[start]), float(values[k - 1])])
            start = None
    return out


def accuracy_table(err: xr.DataArray, tol: float) -> dict[str, list]:
    """Per Λ, the runs of the α grid with |err| <= tol ([first, last] pairs; empty if none)."""
    return {f"{lam:.3g}": runs(err.alpha.values, np.abs(err.sel(Lambda=lam).values) <= tol)
            for lam in err.Lambda.values}


def lambda_band(err: xr.DataArray, tol: float, alpha_min: float) -> list[list[float]]:
    """The runs of the Λ grid at which every α >= alpha_min is within tol."""
    rows = np.abs(err.where(err.alpha >= alpha_min)).max("alpha") <= tol
    return runs(err.Lambda.values, rows.values)


def _band_text(band) -> str:
    if not band:
        return "no Lambda of the grid"
    return "Lambda in " + " and ".join(f"[{lo:.3g}, {hi:.3g}]" for lo, hi in band)


def _accuracy(ds, factor, evidence):
    err = relative_error(ds, factor)
    worst = float(abs(err).max())
    where = err.where(abs(err) == abs(err).max(), drop=True)
    measured = {"max |fit/exact - 1|": worst, "at Lambda": float(where.Lambda[0]), "at alpha": float(where.alpha[0])}
    for tol in TOLERANCES:
        measured[f"share within {tol:.0%}"] = float((abs(err) <= tol).mean())
        measured[f"Lambda band within {tol:.0%} (alpha >= 0.05)"] = lambda_band(err, tol, 0.05)
        measured[f"alpha range within {tol:.0%} by Lambda"] = accuracy_table(err, tol)
    b5, b1 = (_band_text(measured[f"Lambda band within {t} (alpha >= 0.05)"]) for t in ("5%", "1%"))
    off = err.where(abs(err) > TOLERANCES[1])
    measured["share of the points off by > 5 % where the fit is too stiff"] = float((off > 0).sum() / off.count())
    return claims.judge(
        f"dvorkin-{factor}-accuracy", measured, claims.holds(worst <= TOLERANCES[1]), evidence,
        f"Over Lambda in [{float(err.Lambda.min()):g}, {float(err.Lambda.max()):g}], alpha in "
        f"[{float(err.alpha.min()):g}, {float(err.alpha.max()):g}] the fit is off the exact model by up to "
        f"{worst:.0%} (at Lambda = {measured['at Lambda']:.3g}, alpha = {measured['at alpha']:.3g}); "
        f"{measured['share within 5%']:.0%} of the grid is within 5 %, {measured['share within 1%']:.0%} within "
        f"1 %. Every alpha >= 0.05 is within 5 % for {b5} and within 1 % for {b1}. Where it is off by more "
        f"than 5 %, the fit is too stiff at "
        f"{measured['share of the points off by > 5 % where the fit is too stiff']:.0%} of the points "
        "(soft cement below the band, stiff cement above it).",
    )


def judge_factors_claims(ds: xr.Dataset, evidence: str) -> list[dict]:
    """Verdicts on the conversion, the model's identity, the fit's accuracy and bounds, the libraries, the scenes."""
    hm = float(abs(ds.hertz_mindlin_rel_diff).max())
    conv = max(float(abs(ds[f"{m}_converted"] / lib - 1).max())
               for m in ("K", "G") for lib in (ds[f"{m}_open_petro"], ds[f"{m}_rockphypy"].sel(scheme=2)))
    same_mc = float(abs(ds.scene_Sn_same_Mc / ds.scene_Sn_fit - 1).max())
    err_n = relative_error(ds, "Sn")
    band = lambda_band(err_n, 0.034, 0.05)
    inside = np.zeros(err_n.Lambda.size, bool)
    for lo, hi in band:
        inside |= (err_n.Lambda.values >= lo) & (err_n.Lambda.values <= hi)
    core = float(abs(err_n.where(err_n.alpha >= 0.05).isel(Lambda=inside)).max()) if band else float("nan")
    gap = float(abs(ds.Sn_parabolic / ds.Sn_exact - 1).max())
    above = {f: ds[f"{f}_fit"].sel(library="open_petro_elastic") / ds[f"{f}_rigid"] for f in ("Sn", "St")}
    exact_max = max(float((ds[f"{f}_exact"] / ds[f"{f}_rigid"]).max()) for f in ("Sn", "St"))
    bound = {f"max {f} fit/rigid bond": float(above[f].max()) for f in above}
    bound |= {f"share of the box where {f} fit > rigid bond": float((above[f] > 1).mean()) for f in above}
    bound["max exact/rigid bond"] = exact_max
    lib = {f"max |rockphypy/open_petro - 1| {f}": float(abs(ds[f"{f}_fit"][0] / ds[f"{f}_fit"][1] - 1).max())
           for f in ("Sn", "St")}
    lib["max |K, G rockphypy/open_petro - 1|"] = max(
        float(abs(ds.K_rockphypy.sel(scheme=2) / ds.K_open_petro - 1).max()),
        float(abs(ds.G_rockphypy.sel(scheme=2) / ds.G_open_petro - 1).max()))
    k_ratio = ds.K_rockphypy.sel(scheme=1) / ds.K_rockphypy.sel(scheme=2)
    lib["K scheme 1/scheme 2 at one porosity"] = [float(k_ratio.min()), float(k_ratio.max())]
    alpha_ratio = ds.alpha_scheme1 / ds.alpha
    lib["alpha scheme 1/scheme 2"] = [float(alpha_ratio.min()), float(alpha_ratio.max())]
    lib_diff = max(v for k, v in lib.items() if k.startswith("max"))
    scenes = {}
    for cement in ds.cement.values:
        s = ds.sel(cement=cement)
        scenes[str(cement)] = {"Lambda_n": float(s.Lambda_n), "Lambda_t": float(s.Lambda_t),
                               "max |K_lib/K_exact - 1|": float(abs(s.K_open_petro / s.K_exact - 1).max()),
                               "max |G_lib/G_exact - 1|": float(abs(s.G_open_petro / s.G_exact - 1).max())}
    scene_worst = max(max(v["max |K_lib/K_exact - 1|"], v["max |G_lib/G_exact - 1|"]) for v in scenes.values())
    return [
        claims.judge(
            "dvorkin-conversion", {"Hertz-Mindlin packs, max rel. diff": hm, "contact cement, max rel. diff": conv},
            claims.holds(hm <= 1e-12 and conv <= 1e-12), evidence,
            "The affine pack average K = C_n(1 - phi)/(12 pi R C_z), G = C_n(1 - phi)/(20 pi R)(1/C_z + 1.5/C_x) "
            f"reproduces both libraries' Hertz-Mindlin moduli from C2z, C2x at the Hertz radius to {hm:.1e}; "
            "with 1/C_z = 2 pi R M_c Sn and 1/C_x = 2 pi R G_c St it reproduces their contact-cement K_dry, "
            f"G_dry to {conv:.1e}. A centre-to-centre spring is k = 1/(2C) = pi R M_c Sn.",
        ),
        claims.judge(
            "dvorkin-same-model", {"Sn change for another cement of the same M_c": same_mc,
                                   "Lambda band within 3.4 % (alpha >= 0.05)": band,
                                   "max |fit/exact - 1| on that band": core, "max |parabolic/sphere - 1|": gap},
            claims.holds(same_mc <= 1e-12 and bool(band)), evidence,
            f"Sn depends on the cement only through its constrained modulus M_c (to {same_mc:.0e}), as E2 = M_c "
            f"in eq. (5). The fit agrees with the exact touching-grain model within 3.4 % for {_band_text(band)} "
            f"and alpha >= 0.05 (max {core:.2%} there), a region where a fit of the same model is expected to "
            f"hold; the sphere and parabolic gaps differ by up to {gap:.1%}.",
        ),
        _accuracy(ds, "Sn", evidence),
        _accuracy(ds, "St", evidence),
        claims.judge(
            "dvorkin-rigid-bond-bound", bound, claims.holds(max(float(a.max()) for a in above.values()) <= 1.0),
            evidence,
            "No stiffness of the model can exceed the rigid bond (cement infinitely stiff, grain bonded over "
            f"r <= a): the exact factors stay below it (max ratio {exact_max:.4f}). The fits exceed it by up to "
            f"{bound['max Sn fit/rigid bond'] - 1:.0%} (Sn) and {bound['max St fit/rigid bond'] - 1:.0%} (St): at "
            "small alpha for soft cement (the constant terms N3, T3 give Sn, St > 0 as alpha -> 0) and everywhere "
            "for stiff cement (their linear coefficients fall more slowly than the bound's 1/Lambda).",
        ),
        claims.judge(
            "dvorkin-libraries", lib, claims.holds(lib_diff <= 1e-12), evidence,
            f"rockphypy and open_petro_elastic code the same Sn, St, K_dry and G_dry (to {lib_diff:.0e}). "
            "They differ in what surrounds the fit: rockphypy offers scheme 1 (cement at the contacts) and "
            "scheme 2, open_petro_elastic only scheme 2, so one porosity gives alpha and K_dry that differ by "
            "the factors measured; open_petro_elastic caps alpha at 1 (np.clip with its arguments reversed, "
            "which evaluates min(alpha, 1)) and has a shear_reduction factor; rockphypy's hertzmindlin "
            "documents f = 1 as 'infinitely smooth' where its formula gives the no-slip (rough) pack at f = 1.",
        ),
        claims.judge(
            "dvorkin-scenes", scenes, claims.holds(scene_worst <= TOLERANCES[1]), evidence,
            "Quartz grains; K_dry and G_dry of the libraries against the pack average of the exact per-contact "
            f"compliances over alpha in [{float(ds.alpha.min()):g}, {float(ds.alpha.max()):g}]; worst "
            f"{scene_worst:.1%}. The shear error is the larger where Lambda_t is small (clay).",
        ),
    ]


def judge_touching_claims(ds: xr.Dataset, evidence: str) -> list[dict]:
    """Verdicts on the film-to-touching connection, the closed forms as d -> inf and Dvorkin's value."""
    film = ds.d < 1.0
    eq7 = float(abs(ds.C_parabolic.where(film) / ds.C_eq7 - 1).max())
    far = ds.C_sphere.isel(d=-1) / ds.C_touch - 1.0
    tail = (np.log(abs(ds.C_sphere.isel(d=[-3, -1]) / ds.C_touch - 1)).diff("d")
            / np.log(ds.d.isel(d=[-3, -1])).diff("d"))
    slope = [float(tail.min()), float(tail.max())]
    R = 1.0
    log_law = ds.C1 * ds.C2 * 2 * np.pi * R * ds.binder_modulus * np.log1p(ds.d)
    log_dev = float(abs(log_law - 1).max())
    share = {f"{p}, {c}": float(ds.C_touch.sel(problem=p, cement=c) - 1) for p in ds.problem.values
             for c in ds.cement.values}
    best_err = (ds.C_best.isel(d=-1) / ds.C_sphere.isel(d=-1) - 1)
    dv = {f"{p}, {c}": float(ds.C_dvorkin.sel(problem=p, cement=c) / ds.C_touch.sel(problem=p, cement=c) - 1)
          for p in ds.problem.values for c in ds.cement.values}
    dv_worst = max(abs(v) for v in dv.values())
    dv = {"worst |C_fit/C_exact - 1|": dv_worst, **dv}
    dmax = float(ds.d.max())
    return [
        claims.judge(
            "touching-connects", {"max |parabolic gap/eq. (7) - 1| (d < 1)": eq7,
                                  f"max |C(d = {dmax:g})/C_touch - 1|": float(abs(far).max()),
                                  "log-log slope of C/C_touch - 1 in d (tail)": slope},
            claims.holds(eq7 <= 1e-10 and float(abs(far).max()) <= 1e-6 and abs(np.mean(slope) + 1) <= 0.05),
            evidence,
            f"For d < 1 the sphere-gap solver with the parabolic gap is eq. (7) (agreement {eq7:.0e}); as d grows "
            f"the compliance tends to the touching value like 1/d (slope {slope[0]:.3f} to {slope[1]:.3f}), i.e. "
            "linearly in h0: one continuous curve from the paper's range to touching grains.",
        ),
        claims.judge(
            "touching-closed-form-log-decay", {"max |C1 2 pi R E2 ln(1 + d) - 1|": log_dev,
                                               f"C1/C2 at d = {dmax:g}": float(ds.C1.isel(d=-1).max())},
            claims.holds(log_dev <= 1e-12), evidence,
            "C1 = h0 d/(pi a^2 E2 ln(1 + d)) = 1/(2 pi R E2 ln(1 + d)) at fixed R: the closed forms' binder term "
            f"falls like 1/ln(1 + d) (to {log_dev:.0e}); at d = {dmax:g} it is still "
            f"{float(ds.C1.isel(d=-1).max()):.1%} of C2.",
        ),
        claims.judge(
            "touching-binder-term-vanishes", {"(C_touch - C2)/C2": share,
                                              f"best estimate/exact - 1 at d = {dmax:g}":
                                                  [float(best_err.min()), float(best_err.max())]},
            claims.holds(max(share.values()) <= 0.01), evidence,
            "With the binder term falling like 1/ln(1 + d), the closed forms tend to the rigid bond C2 as the "
            "film vanishes. The exact model keeps a finite binder share at touching (h0 = 0: the pressure is "
            "bounded at the axis, the binder carries the load away from it): "
            + ", ".join(f"{k} {v:.0%}" for k, v in share.items())
            + "; the closed forms' error grows toward minus that share.",
        ),
        claims.judge(
            "touching-dvorkin-value", dv, claims.holds(dv_worst <= TOLERANCES[1]), evidence,
            f"Dvorkin's touching compliance (fit, converted) against the exact one at alpha = {ds.attrs['alpha']:g} "
            f"for quartz grains: worst {dv_worst:.1%}.",
        ),
    ]
