r"""One HTML-table helper for the whole book: compact, styled, numbers formatted and never wrapped.

The book's notebook outputs are HTML, and a Markdown table in an output is not
rendered, so every table of the book goes through :func:`html_table`:

* numbers are formatted by one rule per column (a format spec such as
  ``".4f"`` or ``".2e"``, or a callable), with a true minus sign and an
  exponent written as a power of ten (``1.2×10⁻³``), so that a cell reads as
  mathematics and not as program output;
* numeric cells are right-aligned in tabular figures and do not wrap
  (``white-space: nowrap``), so a value is never split across two lines;
* NaN and None print as a dash, or as a caller's word for a missing value;
* text is HTML-escaped unless it is wrapped in :class:`Raw` (e.g. inline
  MathJax, ``Raw(r"\(\Delta Y\)")``); in escaped text (cells, headings and
  the caption) a ``$...$`` pair is inline mathematics, so a table writes
  ``"$r_h$ = 0.2"`` and the reader sees :math:`r_h` typeset, never ``r_h``;
* the table carries the ``mathjax_process`` class: the book's MathJax
  typesets only marked containers, and notebook outputs are not marked;
* the styles are inline, so the table looks the same in the book, in
  JupyterLab and in a widget's saved output.

The returned :class:`HTMLTable` is a ``str`` with ``_repr_html_``: a notebook
cell that ends with it shows the table.
"""

from __future__ import annotations

import math
import numbers
import re
from html import escape as _escape

__all__ = ["Raw", "HTMLTable", "format_number", "html_table"]

_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")

_TABLE = "border-collapse:collapse;margin:0.6em 0;font-size:0.88em;line-height:1.35;"
_TH = "padding:0.25em 0.6em;border-bottom:1.5px solid #444;text-align:{align};vertical-align:bottom;font-weight:600;"
_TD = "padding:0.2em 0.6em;border-bottom:1px solid #ddd;text-align:{align};vertical-align:top;"
_NUM = "white-space:nowrap;font-variant-numeric:tabular-nums;"
_CAPTION = "caption-side:bottom;text-align:left;font-size:0.92em;padding-top:0.3em;color:#444;"


#: ``$...$`` in table text: inline math (no newline inside, no empty pair)
_INLINE_MATH = re.compile(r"\$([^$\n]+)\$")


def escape(text: str) -> str:
    """HTML-escape ``text``; each ``$...$`` pair becomes MathJax inline math ``\\(...\\)``."""
    parts = _INLINE_MATH.split(str(text))
    # split gives text, math, text, math, ..., text
    return "".join(_escape(p) if i % 2 == 0 else rf"\({_escape(p, quote=False)}\)" for i, p in enumerate(parts))


class Raw(str):
    """Trusted HTML (or MathJax) for a cell or header: inserted without escaping."""


class HTMLTable(str):
    """An HTML table string that Jupyter displays as HTML."""

    def _repr_html_(self) -> str:
        return str(self)


def format_number(x, spec: str = ".4g") -> str:
    """Format a number for a table: true minus sign, powers of ten instead of ``e``-notation.

    Parameters
    ----------
    x : number
    spec : str
        A Python format spec (``".4f"``, ``".2e"``, ``".3g"``, ``"+.5f"``, ``".1%"``, ``"d"``).

    Returns
    -------
    str
        E.g. ``format_number(-0.0018, ".2e")`` gives ``"−1.80×10⁻³"``.
    """
    text = format(x, spec)
    mantissa, sep, exponent = text.partition("e")
    if sep:
        exp = int(exponent)
        text = mantissa if exp == 0 else f"{mantissa}×10{str(exp).translate(_SUPERSCRIPT)}"
    return text.replace("-", "−")


def _is_number(x) -> bool:
    return isinstance(x, numbers.Number) and not isinstance(x, bool)


def _cell(x, fmt, missing):
    """(html, is_numeric) of one cell."""
    if x is None or (_is_number(x) and isinstance(x, numbers.Real) and math.isnan(x)):
        return escape(missing), True
    if callable(fmt):
        out = fmt(x)
        return (out if isinstance(out, Raw) else escape(str(out))), _is_number(x)
    if _is_number(x):
        return escape(format_number(x, fmt or ".4g")), True
    if isinstance(x, Raw):
        return str(x), False
    return escape(str(x)), False


def html_table(headers, rows, *, formats=None, caption: str | None = None, missing: str = "—",
               align=None) -> HTMLTable:
    r"""A compact, styled HTML table with properly formatted, unbreakable numbers.

    Parameters
    ----------
    headers : sequence of str
        Column headings (escaped unless :class:`Raw`).
    rows : iterable of sequences
        One sequence per row, as long as ``headers``. Numbers are formatted by
        ``formats``; strings are escaped unless :class:`Raw`.
    formats : str, callable, sequence or dict, optional
        How to format the numbers: one format spec or callable for every
        column, a sequence with one entry per column (None for the default),
        or a dict from column index or heading to an entry. Default ``".4g"``.
    caption : str, optional
        A caption under the table.
    missing : str
        Text for None and NaN.
    align : sequence of str, optional
        ``"left"``, ``"right"`` or ``"center"`` per column; default right for
        columns whose cells are all numbers and left otherwise.

    Returns
    -------
    HTMLTable

    Raises
    ------
    ValueError
        If a row's length differs from the number of headers, or ``align``
        or ``formats`` has the wrong length or an unknown entry.
    """
    headers = list(headers)
    ncol = len(headers)
    rows = [list(r) for r in rows]
    for i, r in enumerate(rows):
        if len(r) != ncol:
            raise ValueError(f"rows[{i}] must have len(headers) = {ncol} cells; got {len(r)}")
    if formats is None or isinstance(formats, str) or callable(formats):
        fmts = [formats] * ncol
    elif isinstance(formats, dict):
        fmts = [formats.get(j, formats.get(h)) for j, h in enumerate(headers)]
    else:
        fmts = list(formats)
        if len(fmts) != ncol:
            raise ValueError(f"formats must have len(headers) = {ncol} entries; got {len(fmts)}")
    cells = [[_cell(x, fmts[j], missing) for j, x in enumerate(r)] for r in rows]
    if align is None:
        align = ["right" if rows and all(c[j][1] for c in cells) else "left" for j in range(ncol)]
    align = list(align)
    if len(align) != ncol or any(a not in ("left", "right", "center") for a in align):
        raise ValueError(f"align must give 'left', 'right' or 'center' for each of the {ncol} columns; got {align!r}")
    head = "".join(
        f'<th style="{_TH.format(align=a)}">{h if isinstance(h, Raw) else escape(str(h))}</th>'
        for h, a in zip(headers, align)
    )
    body = "".join(
        "<tr>"
        + "".join(
            f'<td style="{_TD.format(align=a)}{_NUM if numeric else ""}">{html}</td>'
            for (html, numeric), a in zip(r, align)
        )
        + "</tr>"
        for r in cells
    )
    cap = f'<caption style="{_CAPTION}">{escape(caption)}</caption>' if caption else ""
    return HTMLTable(
        f'<table class="hs-table mathjax_process" style="{_TABLE}">{cap}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>'
    )
