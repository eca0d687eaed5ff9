r"""The appendix of Koens et al.: the coefficients of :math:`\mathbf M_{r,\alpha}`, as printed.

The appendix (section "M_{r,alpha} coefficients") lists the four entries of
the connection of Eq. ``linear`` for :math:`\zeta_\perp = 2\zeta_\parallel`,
each multiplied by a common denominator :math:`\beta` and a prefactor. They
are transcribed here literally, in the paper's mixed variables
:math:`(\alpha, r_h, k)`; k is eliminated only at evaluation time, through
Eq. ``inext``, :math:`k=\sqrt{1-\alpha^2}/r_h`, as the appendix instructs.

Nothing here is corrected. Chapter 3 compares these expressions with the
numerical solver and with an independent sympy derivation
(:mod:`helixswim.paper.symbolic.connection`) and finds that the translation row
agrees exactly, while the rotation row has the opposite sign (see
:func:`helixswim.paper.claims.maps.appendix_rotation_sign` for the erratum record).

Numerical conditioning
----------------------
The printed form is a ratio of trigonometric polynomials whose leading terms
cancel as :math:`k\to 0` (large :math:`r_h`, or :math:`\alpha\to 1`):
:math:`\beta = O(k^{4})` (and so are the numerators) while individual terms
are O(1). In double precision the printed formulas therefore lose about
:math:`4\log_{10}(1/k)` digits. :func:`appendix_connection_mp` evaluates the *same* literal
expressions with mpmath at any precision, which is what the comparison over
the whole domain uses.

References
----------
Koens, Zhang, Moeller, Mourran & Lauga, appendix, and Eqs. (linear), (inext).
"""

from __future__ import annotations

import math

import numpy as np

from ..._checks import broadcast, check_alpha, check_positive
from ...solver import connection

__all__ = ["appendix_beta", "appendix_connection", "appendix_connection_mp", "appendix_check_grid", "appendix_row_errors"]


def _printed(a, r, k, sin, cos):
    """The appendix's five expressions, literally (any backend providing sin and cos)."""
    a2 = a * a
    a4 = a2 * a2
    a6 = a4 * a2
    # beta, the common denominator
    beta = (
        3 * (a2 - 8) * (a2 - 1) ** 2
        + 32 * a2 * (a2 + 3) ** 2 * k**4
        - 24 * (a - 1) * (a + 1) * (a4 - 9 * a2 + 24) * k**2
        + 8 * (a2 - 1) * k * (a4 * (4 * k**2 - 3) + 3 * a2 * (4 * k**2 - 11) + 24) * sin(2 * k)
        + 48 * a2 * (a4 + 10 * a2 - 11) * k**2 * cos(2 * k)
        - 3 * a2 * (a4 - 10 * a2 + 17) * cos(4 * k)
        + 24 * cos(4 * k)
    )
    # beta M^{Y,r} / 8
    yr = (
        -3 * (a2 - 1) * (a4 * (k**2 - 4) + a2 * (2 - 3 * k**2) - 12) * cos(3 * k)
        - 4 * k * (5 * a6 * (k**2 - 3) + 12 * a4 * (k**2 - 1) + 3 * a2 * (5 * k**2 - 4) + 39) * sin(k)
        + (-6 * (2 * a6 - 3 * a4 + 7 * a2 - 6) + 8 * a2 * (a4 + 4 * a2 + 3) * k**4) * cos(k)
        + (-45 * a6 - 60 * a4 + 57 * a2 + 48) * k**2 * cos(k)
        + 12 * (a6 - 2 * a4 + 2 * a2 - 1) * k * sin(3 * k)
    )
    # r_h beta M^{Y,alpha} / (16 alpha)
    ya = (
        (3 * a2 * (4 * r**2 + 8 * k**2 + 9) + 3 * (r**2 + 6) + a4 * (8 * k**2 - 45)) * cos(k)
        + 3 * (1 - 4 * a2) * r**2 * k * sin(3 * k)
        - k * (20 * a4 + 12 * a2 * (5 * r**2 + 1) + 33 * r**2) * sin(k)
        - 3 * (a4 + a2 * (4 * r**2 - 3) + r**2 + 2) * cos(3 * k)
    )
    # beta M^{theta,r} / (24 k alpha)
    tr = (
        (a2 + 4) * a2 * k * (8 * k**2 - 21) * sin(k)
        + 3 * ((a2 - 1) ** 2 + 4 * (a4 + 8 * a2 + 7) * k**2) * cos(k)
        + 3 * k * (8 * k**2 - 29) * sin(k)
        - 3 * (a2 - 1) ** 2 * cos(3 * k)
        - (a4 - 4 * a2 + 3) * k * sin(3 * k)
    )
    # r_h beta M^{theta,alpha} / 48
    ta = (
        (3 * a2 - 2) * r**2 * k * cos(3 * k)
        + k * (12 * a4 + 76 * a2 + (2 - 3 * a2) * r**2 - 24) * cos(k)
        + (a2 * (-21 * a2 + 8 * (a2 + 3) * k**2 - 65) + 22) * sin(k)
        - (a4 - 3 * a2 + 2) * sin(3 * k)
    )
    m = (
        (8 * yr / beta, 16 * a * ya / (r * beta)),
        (24 * k * a * tr / beta, 48 * ta / (r * beta)),
    )
    return m, beta


def _inputs(alpha, rh):
    a = check_alpha(alpha)
    r = check_positive(rh, "rh")
    a, r = broadcast(alpha=a, rh=r)
    return a, r, np.sqrt((1.0 - a) * (1.0 + a)) / r


def appendix_beta(alpha, rh):
    r"""The appendix's common denominator :math:`\beta(\alpha, k)`, as printed (double precision).

    Parameters
    ----------
    alpha : array_like
        In [0, 1).
    rh : array_like
        In (0, inf); k follows from Eq. ``inext``.

    Returns
    -------
    ndarray
        :math:`\beta`, broadcast over the inputs.

    Raises
    ------
    ValueError
        For alpha outside [0, 1), rh <= 0 or non-finite input.
    """
    a, r, k = _inputs(alpha, rh)
    return _printed(a, r, k, np.sin, np.cos)[1]


def appendix_connection(alpha, rh):
    r"""The appendix's :math:`\mathbf M_{r,\alpha}` for :math:`\zeta_\perp=2\zeta_\parallel`, exactly as printed.

    Parameters
    ----------
    alpha : array_like
        In [0, 1).
    rh : array_like
        In (0, inf).

    Returns
    -------
    ndarray, shape B + (2, 2)
        Rows :math:`(Y, \theta)`, columns :math:`(r_h, \alpha)`, as in
        :func:`helixswim.connection`. Evaluated in double precision: for
        :math:`k = \sqrt{1-\alpha^2}/r_h \lesssim 0.5` the printed form cancels
        catastrophically (see the module notes); use
        :func:`appendix_connection_mp` there.

    Raises
    ------
    ValueError
        For alpha outside [0, 1), rh <= 0 or non-finite input.

    Notes
    -----
    .. math::
        \frac{\beta M^{Y,r}}{8},\quad \frac{r_h\beta M^{Y,\alpha}}{16\alpha},\quad
        \frac{\beta M^{\theta,r}}{24k\alpha},\quad \frac{r_h\beta M^{\theta,\alpha}}{48}

    are the printed polynomials in :math:`\alpha, r_h, k, \cos nk, \sin nk`.

    References
    ----------
    Koens et al., appendix ("M_{r,alpha} coefficients").
    """
    a, r, k = _inputs(alpha, rh)
    with np.errstate(divide="ignore", invalid="ignore"):
        m, _ = _printed(a, r, k, np.sin, np.cos)
    return np.stack([np.stack(row, axis=-1) for row in m], axis=-2)


def appendix_connection_mp(alpha, rh, *, dps: int | None = None):
    r"""The same printed expressions evaluated in mpmath arbitrary precision.

    Parameters
    ----------
    alpha : array_like
        In [0, 1).
    rh : array_like
        In (0, inf).
    dps : int, optional
        Decimal digits. By default 30 plus :math:`8\log_{10}(1/k)`, twice the
        digits the printed form loses to cancellation, so the result is good to
        double precision everywhere.

    Returns
    -------
    ndarray of float, shape B + (2, 2)

    Raises
    ------
    ValueError
        For alpha outside [0, 1), rh <= 0 or non-finite input.
    """
    import mpmath  # lazy: arbitrary precision only for this reference evaluation

    a, r, _ = _inputs(alpha, rh)
    out = np.empty(a.shape + (2, 2))
    for idx in np.ndindex(a.shape):
        ai, ri = float(a[idx]), float(r[idx])
        k_est = math.sqrt((1 - ai) * (1 + ai)) / ri
        digits = dps if dps is not None else 30 + int(8 * max(0.0, -math.log10(max(k_est, 1e-300))))
        with mpmath.workdps(digits):
            am, rm = mpmath.mpf(ai), mpmath.mpf(ri)
            km = mpmath.sqrt((1 - am) * (1 + am)) / rm
            m, _ = _printed(am, rm, km, mpmath.sin, mpmath.cos)
            out[idx] = [[float(m[0][0]), float(m[0][1])], [float(m[1][0]), float(m[1][1])]]
    return out


def appendix_check_grid():
    r"""The :math:`(\alpha, r_h)` grid on which the book and the claims compare the appendix with the solver.

    Returns
    -------
    alpha, rh : ndarray, shape (7, 9)
        :math:`\alpha\in\{10^{-3},0.1,0.3,0.5,0.7,0.9,0.99\}` by nine
        :math:`r_h` from :math:`10^{-3}` to :math:`10^{3}`, log-spaced.
    """
    return np.meshgrid([1e-3, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99], np.geomspace(1e-3, 1e3, 9), indexing="ij")


def appendix_row_errors(alpha, rh, *, flip_rotation: bool = True):
    r"""Largest error of each row of the printed connection against the solver, relative to the row's scale.

    Parameters
    ----------
    alpha, rh : array_like
        Configurations, as for :func:`appendix_connection_mp`.
    flip_rotation : bool
        Compare minus the printed rotation row (the paper's own :math:`\theta`
        convention; the print has the opposite sign, claim ``appendix-rotation-sign``).

    Returns
    -------
    err_y, err_theta : float
        :math:`\max|M^{printed}-M|/\max_j|M_{\cdot j}|` over the grid for the
        translation row and the rotation row, the scale being the largest entry
        of that row of the solver's connection at each configuration.

    Raises
    ------
    ValueError
        For alpha outside [0, 1), rh <= 0 or non-finite input.
    """
    num, printed = connection(alpha, rh), appendix_connection_mp(alpha, rh)
    sign = np.array([1.0, -1.0 if flip_rotation else 1.0])[:, None]
    err = np.abs(printed * sign - num) / np.abs(num).max(axis=-1, keepdims=True)
    return float(err[..., 0, :].max()), float(err[..., 1, :].max())
