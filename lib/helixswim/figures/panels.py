r"""Figure panels of the chapters, drawn on axes the caller makes.

Each function takes Matplotlib axes and the arrays of a computation (from
:mod:`helixswim.analysis`), draws one figure of a chapter and returns the axes,
so that a notebook cell is a call and a sentence. The house style (colours,
log ticks, labels) comes from :mod:`helixswim.figures.plotting`, which these
panels build on.
"""

from __future__ import annotations

import numpy as np

from . import plotting

__all__ = ["plot_nearwall_sweep"]

#: colour of the band of heights where a drag law is outside its range of validity
INVALID_SHADE = "0.85"


def plot_nearwall_sweep(axes, sweep: dict, *, free=None, h_min: float | None = None):
    r"""Fig. 6: net translation and rotation against the initial height, with the law's invalid heights shaded.

    Parameters
    ----------
    axes : pair of Axes
    sweep : dict
        From :func:`helixswim.analysis.symmetry_studies.nearwall_displacements`
        (``h``, ``dY``, ``dtheta``).
    free : (float, float), optional
        Free-space :math:`(\Delta Y, \Delta\theta)`, drawn dashed.
    h_min : float, optional
        Least height at which the near-wall law is valid for the whole filament
        (:func:`helixswim.analysis.symmetry_studies.nearwall_min_height`); the
        heights below it are shaded and their points drawn open.

    Raises
    ------
    ValueError
        If ``h_min`` is not a positive finite number.
    """
    plotting.plot_height_sweep(axes, sweep, free=free)
    if h_min is None:
        return axes
    h_min = float(h_min)
    if not (np.isfinite(h_min) and h_min > 0):
        raise ValueError(f"h_min must be a positive finite height; got {h_min!r}")
    h = np.asarray(sweep["h"], dtype=float)
    low = h < h_min
    for ax, key in zip(axes, ("dY", "dtheta")):
        left = min(ax.get_xlim()[0], 0.9 * h.min())
        ax.axvspan(left, h_min, color=INVALID_SHADE, zorder=0, lw=0,
                   label="outside the law's range" if ax is axes[0] else None)
        ax.set_xlim(left=left)
        if low.any():  # the invalid points, drawn open over the line
            ax.plot(h[low], np.asarray(sweep[key])[low], "o", ms=4, mfc="white",
                    color=plotting.MODEL_COLOURS["full"], zorder=3)
    axes[0].legend()
    return axes
