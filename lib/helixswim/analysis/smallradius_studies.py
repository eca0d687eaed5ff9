r"""Chapter 2's studies of the small-helix-radius limit (sect. 3 of the paper).

The grids and computations that chapter 2 and the claims of
:mod:`helixswim.paper.claims.smallamp` share, so that both read one source:

* :data:`K_GRID`, :data:`RATIOS` and :func:`solver_coefficients` -- the
  eps-coefficients of the full solver at which the printed and the derived
  expansions are compared;
* :func:`eps_scaling` -- the full solver's net displacement of the gel loop's
  path scaled by eps (the eps^3 law);
* :data:`PHIS`, :data:`PHASE_MODELS`, :func:`phase_results` and
  :func:`phase_maxima` -- the phase figure, Fig. 3, under every model.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..drag import RFT
from ..models.smallradius import scaled_gel_loop, solver_expansion
from ..strokes import net_displacement
from .phase import phase_scan

__all__ = ["K_GRID", "RATIOS", "PHIS", "PHASE_MODELS", "solver_coefficients", "eps_scaling", "phase_results",
           "phase_maxima"]

#: wavenumbers at which printed, derived and solver are compared
K_GRID = np.linspace(0.5, 20.0, 60)
#: drag ratios zeta_perp / zeta_par used in the comparisons
RATIOS = (2.0, 1.0, 3.7)
#: phases of the Fig. 3 scan
PHIS = np.linspace(0.0, 2 * np.pi, 64, endpoint=False)
#: models of the phase figure: key of strokes.MODELS -> label
PHASE_MODELS = {
    "full": "full solver",
    "small_radius": "derived, k from alphasmall",
    "small_radius_exact_k": "derived, k exact",
    "printed": "printed, k from alphasmall",
    "printed_exact_k": "printed, k exact",
}


@lru_cache(maxsize=None)
def solver_coefficients(ratio: float, rho_dot: float, k_dot: float):
    """eps-coefficients of the full solver at :data:`K_GRID` (rho = 1), all quantities."""
    out = {}
    for q in ("velocities", "deformation", "resistance"):
        out.update(solver_expansion(K_GRID, quantity=q, rho=1.0, rho_dot=rho_dot, k_dot=k_dot, drag=RFT(ratio)))
    return out


def eps_scaling(eps, ratio=2.0):
    """Full-solver net displacement of :func:`scaled_gel_loop` (phi = 0) at each eps, shape (len(eps), 2)."""
    return np.array([net_displacement(scaled_gel_loop(e), drag=RFT(ratio), rtol=1e-10) for e in eps])


@lru_cache(maxsize=None)
def phase_results():
    """Fig. 3: (dY, dtheta) over :data:`PHIS` for every model of :data:`PHASE_MODELS`."""
    return {m: phase_scan(PHIS, model=m) for m in PHASE_MODELS}


def phase_maxima():
    """Largest |dY| and |dtheta| over :data:`PHIS`, per model: {model: (max |dY|, max |dtheta|)}."""
    return {m: (np.abs(v[:, 0]).max(), np.abs(v[:, 1]).max()) for m, v in phase_results().items()}
