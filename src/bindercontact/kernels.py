r"""Ring kernels of the axisymmetric Boussinesq problem, eqs. (8) and (A1)–(A4).

Convention: the paper's ring integral is

.. math:: I(k) = \int_0^{2\pi} \frac{d\theta}{\sqrt{1 - k\cos\theta}},
          \qquad k = \frac{2 r \rho}{r^2 + \rho^2} \in [0, 1],

so that :math:`I(k)/\sqrt{r^2+\rho^2}` is the potential at radius ``r`` of a unit
ring of radius ``rho``. Substituting :math:`\theta = \pi - 2\varphi` gives the
exact form

.. math:: I(k) = \frac{4}{\sqrt{1+k}}\,K(m), \qquad m = \frac{2k}{1+k},
          \qquad 1 - m = \frac{1-k}{1+k},

with :math:`K` the complete elliptic integral of the first kind in the *parameter*
convention (scipy's). The complementary parameter is formed directly from
``1 - k`` (exact in floating point for k >= 1/2) and passed to
:func:`scipy.special.ellipkm1`, so no digits are lost as k -> 1, where
:math:`I(k) \sim \sqrt2\,\ln\!\big(32/(1-k)\big)` diverges logarithmically.

All functions are dimensionless and numpy-vectorized.
"""

from __future__ import annotations

import numpy as np
from scipy.special import ellipkm1

from bindercontact._checks import as_float_array, broadcast, choice, in_range, nonnegative

SQRT2 = np.sqrt(2.0)

#: Z of eq. (A2): pi / (2 ln((sqrt2 + 1)/(sqrt2 - 1))) = pi / (4 asinh 1).
Z = np.pi / (2.0 * np.log((SQRT2 + 1.0) / (SQRT2 - 1.0)))

#: The forms of J1 (A3): as transcribed, and as intended (see :func:`J1`).
J1_FORMS = ("intended", "transcribed")


def _modulus(k, one_minus_k=None) -> tuple[np.ndarray, np.ndarray]:
    """Validated k and its complement 1 - k (given exactly, or formed from k)."""
    if one_minus_k is None:
        k = in_range("k", k, 0.0, 1.0)
        return k, 1.0 - k
    omk = in_range("one_minus_k", one_minus_k, 0.0, 1.0, lo_open=True, hi_open=False)
    if k is None:
        return 1.0 - omk, omk
    k = in_range("k", k, 0.0, 1.0, hi_open=False)  # k may round to 1 when 1 - k is tiny
    clash = np.abs(k + omk - 1.0) > 4 * np.finfo(float).eps
    if clash.any():
        raise ValueError(f"k and one_minus_k disagree: k + one_minus_k = {(k + omk).flat[0]!r} "
                         "(allowed: k + one_minus_k = 1 to rounding; pass k=None with one_minus_k)")
    return k, omk


def ring_integral(k, one_minus_k=None) -> np.ndarray:
    """I(k) of eq. (8), exact, for 0 <= k < 1 (relative accuracy ~1e-15).

    I(0) = 2*pi; I diverges like sqrt(2) ln(32/(1-k)) as k -> 1. Pass
    ``one_minus_k`` when the complement is known more accurately than ``1 - k``
    (``k`` may then be None).
    """
    k, omk = _modulus(k, one_minus_k)
    return 4.0 * ellipkm1(omk / (1.0 + k)) / np.sqrt(1.0 + k)


def ring_kernel(r, rho, diff=None) -> np.ndarray:
    r"""The axisymmetric Boussinesq kernel I(k)/sqrt(r^2 + rho^2) = 4 K(m)/(r + rho).

    ``m = 4 r rho/(r + rho)^2``, complementary ``1 - m = ((r - rho)/(r + rho))^2``.
    Pass ``diff = r - rho`` when it is known exactly (e.g. as a multiple of a panel
    width); otherwise it is formed from the rounded ``r`` and ``rho``. Units: 1/length
    of the inputs. Infinite at r = rho (logarithmic singularity) and singular at
    r = rho = 0.
    """
    r, rho = broadcast(r=nonnegative("r", r), rho=nonnegative("rho", rho))
    d = (r - rho) if diff is None else broadcast(r=r, diff=as_float_array("diff", diff))[1]
    s = r + rho
    with np.errstate(divide="ignore", invalid="ignore"):
        return 4.0 * ellipkm1((d / s) ** 2) / s


def J1(k, form: str = "intended", one_minus_k=None) -> np.ndarray:
    r"""J1(k) of eq. (A3).

    ``form="transcribed"``: :math:`\frac{4}{\sqrt{1+k}}\ln\frac{\sqrt2+\sqrt{1+k}}{1-k}`,
    as the transcription prints it. Its logarithm grows like ``-ln(1-k)``, twice the
    rate of I(k) (``-0.5 ln(1-k)`` times the same prefactor), so the stated
    properties ``I < J`` near k = 1 still hold but ``I_a -> I`` as k -> 1 fails
    (I_a/I -> 2). ``form="intended"`` restores the square root,
    :math:`\frac{4}{\sqrt{1+k}}\ln\frac{\sqrt2+\sqrt{1+k}}{\sqrt{1-k}}`, which has the
    exact logarithmic rate of I(k) and satisfies every property the paper states.
    """
    k, omk = _modulus(k, one_minus_k)
    choice("form", form, J1_FORMS)
    s = np.sqrt(1.0 + k)
    power = 0.5 if form == "intended" else 1.0
    return 4.0 / s * (np.log(SQRT2 + s) - power * np.log(omk))


def J2(k, one_minus_k=None) -> np.ndarray:
    """J2(k) = 4 ln(1 + sqrt2/sqrt(1+k)) of eq. (A3)."""
    k, _ = _modulus(k, one_minus_k)
    return 4.0 * np.log1p(SQRT2 / np.sqrt(1.0 + k))


def J(k, form: str = "intended", one_minus_k=None) -> np.ndarray:
    """J(k) = J1(k) + J2(k), the upper bound of (A1): Z J(k) < I(k) < J(k)."""
    return J1(k, form, one_minus_k) + J2(k, one_minus_k)


def ring_integral_approx(k, form: str = "intended", one_minus_k=None) -> np.ndarray:
    """I_a(k) = (Z(1-k) + k) J1(k) + Z J2(k), eq. (A4).

    With ``form="intended"`` (default), I_a(0) = I(0) = 2 pi exactly and
    I_a/I -> 1 as k -> 1; the largest relative error on [0, 1) is about 4.8 %
    near k = 0.93 (the kernel stage measures it). ``form="transcribed"`` uses the printed
    J1, for which I_a/I -> 2 as k -> 1.
    """
    k, omk = _modulus(k, one_minus_k)
    return (Z * omk + k) * J1(k, form, omk) + Z * J2(k, omk)
