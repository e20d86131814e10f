"""Dense linear algebra shared by the solvers: condition numbers, block elimination."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla


def condition_number(A: np.ndarray) -> float:
    """1-norm condition number estimate of A from its LU factors (LAPACK dgecon)."""
    lu, _ = sla.lu_factor(A)
    rcond, info = sla.lapack.dgecon(lu, np.linalg.norm(A, 1), norm="1")
    if info != 0:
        raise RuntimeError(f"dgecon failed (info={info})")
    return np.inf if rcond == 0.0 else 1.0 / rcond


class BlockTridiagonal:
    """LU-type block elimination of a block-tridiagonal matrix (Schur complements).

    ``diag``: the square diagonal blocks; ``upper[n]`` couples block row n to unknown
    block n + 1 and ``lower[n]`` block row n + 1 to unknown block n (the coupling of
    neighbouring Fourier modes in :mod:`bindercontact.reduced.tangential`). Factorises once;
    :meth:`solve` then costs two sweeps of triangular solves.
    """

    def __init__(self, diag, upper, lower):
        self.upper, self.lower = upper, lower
        self.norm1 = max(
            (np.abs(d).sum(axis=0)
             + (np.abs(lower[n]).sum(axis=0) if n < len(lower) else 0.0)
             + (np.abs(upper[n - 1]).sum(axis=0) if n > 0 else 0.0)).max()
            for n, d in enumerate(diag)
        )
        self.factors = []
        schur = diag[0]
        for n in range(len(diag)):
            if n > 0:
                schur = diag[n] - lower[n - 1] @ sla.lu_solve(self.factors[-1], upper[n - 1])
            self.factors.append(sla.lu_factor(schur, check_finite=False))

    def solve(self, rhs: np.ndarray, trans: bool = False) -> np.ndarray:
        """Solve M x = rhs (or M^T x = rhs); ``rhs`` of shape (blocks, n)."""
        up, low = (self.lower, self.upper) if trans else (self.upper, self.lower)
        t = 1 if trans else 0
        y = [rhs[0]]
        for n in range(1, len(self.factors)):
            prev = sla.lu_solve(self.factors[n - 1], y[-1], trans=t, check_finite=False)
            y.append(rhs[n] - (low[n - 1].T if trans else low[n - 1]) @ prev)
        x = [None] * len(self.factors)
        x[-1] = sla.lu_solve(self.factors[-1], y[-1], trans=t, check_finite=False)
        for n in range(len(self.factors) - 2, -1, -1):
            x[n] = sla.lu_solve(self.factors[n], y[n] - (up[n].T if trans else up[n]) @ x[n + 1],
                                trans=t, check_finite=False)
        return np.stack(x)

    def condition(self) -> float:
        """1-norm condition number, ||M||_1 times Hager's estimate of ||M^-1||_1."""
        shape = (len(self.factors), self.factors[0][0].shape[0])
        size = shape[0] * shape[1]
        v = np.full(shape, 1.0 / size)
        est = 0.0
        for _ in range(5):
            y = self.solve(v)
            est_new = np.abs(y).sum()
            if est_new <= est:
                break
            est = est_new
            z = self.solve(np.sign(y) + (y == 0), trans=True)
            j = np.argmax(np.abs(z))
            if np.abs(z).flat[j] <= np.sum(z * v):
                break
            v = np.zeros(shape)
            v.flat[j] = 1.0
        alt = (-1.0) ** np.arange(size) * (1.0 + np.arange(size) / (size - 1.0))
        est = max(est, 2.0 * np.abs(self.solve(alt.reshape(shape))).sum() / (3.0 * size))
        return float(self.norm1 * est)
