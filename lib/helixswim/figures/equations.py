r"""Display equations that fit the book's column: long sympy results broken over lines.

MathJax 3 does not break a display equation by itself, and a long symbolic
result (a sum of six terms over a denominator, a vector of fractions) runs
past the 672 px column and is clipped. :func:`broken_equation` writes such a
result as an ``aligned`` environment with a fixed number of terms per line:

* a sum is split after every ``terms_per_line`` terms;
* a product with one sum among its factors keeps the other factors in front
  as one prefactor, and the sum, in big brackets, is split as above;
* anything else is written on one line.

:func:`equation_rows` stacks several ``lhs = rhs`` on aligned lines (e.g. a
velocity and an angular velocity that would not fit side by side).
The terms are printed one by one from the expression itself, so the broken
form is the same expression; ``tests/test_equations.py`` checks that every
term appears once, with its sign, and that the lines are short.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["broken_equation", "equation_rows"]


def _join(terms) -> str:
    """LaTeX of a sum of ``terms``, with the sign of each term as the operator."""
    out = ""
    for i, t in enumerate(terms):
        tex = sp.latex(t)
        if tex.startswith("-"):
            out += (" - " if i else "-") + tex[1:].lstrip()
        else:
            out += (" + " if i else "") + tex
    return out


def _lines(terms, per_line: int) -> list[str]:
    chunks = [terms[i:i + per_line] for i in range(0, len(terms), per_line)]
    lines = []
    for j, chunk in enumerate(chunks):
        tex = _join(chunk)
        if j and not tex.startswith("-"):
            tex = "+ " + tex
        lines.append(tex)
    return lines


def broken_equation(lhs: str, expr, *, terms_per_line: int = 3) -> str:
    r"""LaTeX of ``lhs = expr`` broken over lines, for a ``Math`` display.

    Parameters
    ----------
    lhs : str
        LaTeX of the left-hand side, e.g. ``"U^y_2"``.
    expr : sympy expression
    terms_per_line : int
        Terms of the (outer, or bracketed) sum per line, >= 1.

    Returns
    -------
    str
        ``\begin{aligned} ... \end{aligned}``, or ``lhs = ...`` on one line if
        the expression has no sum to split or its sum fits on one line.

    Raises
    ------
    ValueError
        If ``terms_per_line`` is not a positive integer.
    """
    if isinstance(terms_per_line, bool) or not isinstance(terms_per_line, int) or terms_per_line < 1:
        raise ValueError(f"terms_per_line must be a positive integer; got {terms_per_line!r}")
    expr = sp.sympify(expr)
    prefactor, bracket = None, None
    if isinstance(expr, sp.Add):
        bracket = expr
    elif isinstance(expr, sp.Mul):
        sums = [f for f in expr.args if isinstance(f, sp.Add)]
        if len(sums) == 1 and len(sums[0].args) > terms_per_line:
            bracket = sums[0]
            prefactor = sp.Mul(*[f for f in expr.args if f is not bracket])
    if bracket is None or len(bracket.args) <= terms_per_line:
        return f"{lhs} = {sp.latex(expr)}"
    lines = _lines(bracket.as_ordered_terms(), terms_per_line)
    if prefactor is None:
        body = [rf"{lhs} &= {lines[0]}"] + [rf"&\quad {ln}" for ln in lines[1:]]
    else:
        pre = sp.latex(prefactor)
        body = ([rf"{lhs} &= {pre}\,\Big( {lines[0]}"] + [rf"&\qquad {ln}" for ln in lines[1:]])
        body[-1] += r" \Big)"
    return r"\begin{aligned}" + r" \\ ".join(body) + r"\end{aligned}"


def equation_rows(rows) -> str:
    r"""Several equations ``lhs = rhs`` on aligned lines.

    Parameters
    ----------
    rows : sequence of (str, sympy expression or str)
        LaTeX left-hand sides with their right-hand sides (a sympy object is
        printed with ``sympy.latex``; a str is taken as LaTeX).

    Returns
    -------
    str
        ``\begin{aligned} lhs_1 &= rhs_1 \\ ... \end{aligned}``.

    Raises
    ------
    ValueError
        If ``rows`` is empty.
    """
    rows = list(rows)
    if not rows:
        raise ValueError("rows must hold at least one (lhs, rhs) pair")
    lines = [rf"{lhs} &= {rhs if isinstance(rhs, str) else sp.latex(rhs)}" for lhs, rhs in rows]
    return r"\begin{aligned}" + r" \\ ".join(lines) + r"\end{aligned}"
