"""Benchmarks of chapter 3: the connection and both motility maps on 512 x 512 grids.

Two grids, the two of issue 16:

* ``issue``: alpha uniform in [0.05, 0.98], r_h log-uniform in [0.03, 2];
* ``readme``: the grid of :mod:`.core` (alpha cell midpoints of (0, 1), r_h
  log-uniform in [0.005, 10], wavenumbers up to 200); its case keeps the plain
  name ``connection + both motility maps 512x512``, which the report page reads.

For exactly ``RFT`` the connection and both maps come from the closed-form
R, D and their derivatives with one real 2 x 2 factorisation per
configuration (:func:`helixswim.closed_form.connection_and_curl`); the
general complex-step path through the quadrature solver is timed on a
128 x 128 grid of the same ranges (it takes tens of seconds at 512^2), so its
per-configuration cost can be compared. Every case reports ``units``
(configurations) and so its ratio against the plain baseline of the same run.
"""

from __future__ import annotations

import numpy as np

from ...analysis.motility import connection_and_curl
from ...solver import connection
from . import BenchCase, bench_case
from .core import grid as readme_grid

N_GRID = 512


def _issue_grid(n=N_GRID):
    return np.meshgrid(np.linspace(0.05, 0.98, n), np.geomspace(0.03, 2.0, n), indexing="ij")


def _readme_grid(n=N_GRID):
    alpha, rh = readme_grid(n)
    return np.meshgrid(alpha, rh, indexing="ij")


GRIDS = {
    "issue": (_issue_grid, "alpha linspace [0.05, 0.98] x rh geomspace [0.03, 2]"),
    "readme": (_readme_grid, "alpha cell midpoints of (0, 1) x rh geomspace [0.005, 10]"),
}


def _case(name, grid, run, n, method, repeats):
    make, text = GRIDS[grid]
    a, r = make(n)
    return BenchCase(
        name=name,
        run=lambda: run(a, r),
        meta={"grid": f"{n}x{n}: {text}", "method": method, "units": a.size, "unit": "configuration"},
        repeats=repeats,
    )


@bench_case
def connection_512_issue_grid():
    """The real connection M on the issue's 512^2 grid."""
    return _case("connection 512x512 (issue grid)", "issue", connection, N_GRID, "closed form, solver fast path", 5)


@bench_case
def maps_512_issue_grid():
    """Connection plus both motility maps on the issue's 512^2 grid (closed form, one real solve)."""
    return _case("connection + both motility maps 512x512 (issue grid)", "issue", connection_and_curl, N_GRID,
                 "closed-form dR, dD; one real 2x2 factorisation per configuration", 5)


@bench_case
def maps_512_readme_grid():
    """Connection plus both motility maps on the README's 512^2 grid (r_h from 0.005)."""
    # the name the report page reads (book/report.ipynb): the grid of connection_512
    return _case("connection + both motility maps 512x512", "readme", connection_and_curl, N_GRID,
                 "closed-form dR, dD; one real 2x2 factorisation per configuration", 5)


@bench_case
def maps_128_complex_step():
    """The general path (complex step through the quadrature solver) on 128^2 of the issue's grid."""
    return _case("connection + both motility maps 128x128 complex step (issue grid)", "issue",
                 lambda a, r: connection_and_curl(a, r, method="complex_step"), 128,
                 "complex step, 2 complex quadrature solves (the general path)", 1)
