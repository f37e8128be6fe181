"""TeX to MathML when the page is written, so a feedback page's math needs no script.

Chromium (109+), Firefox and Safari lay out MathML Core natively, and screen readers speak it,
so the page shows its formulas in JupyterLab's untrusted HTML viewer and with JavaScript off.
latex2mathml converts; its output is not escaped (``\\text{<b>}`` stays markup, ``\\href``
becomes an attribute), so every formula goes through :func:`.safe_html.clean_mathml`. A formula
longer than ``MAX_TEX`` characters, or one latex2mathml cannot parse, is shown as its TeX source.
MathML Core: https://www.w3.org/TR/mathml-core/
"""

from __future__ import annotations

import html
import re

from .safe_html import clean_mathml

__all__ = ["MAX_TEX", "markdown_to_html", "to_mathml"]

MAX_TEX = 2000
# $$...$$ and \[...\] are display math, $...$ and \(...\) inline (not \$, not across a blank line)
MATH = re.compile(r"\$\$(?P<d1>.+?)\$\$|\\\[(?P<d2>.+?)\\\]|\\\((?P<i2>.+?)\\\)"
                  r"|(?<![\\$])\$(?P<i1>(?:[^$\n\\]|\\.|\n(?!\s*\n))+?)\$", re.S)
# fenced blocks and code spans keep their dollars
CODE = re.compile(r"^(```|~~~).*?^\1[^\n]*$|(`+).+?\2", re.S | re.M)


def to_mathml(tex: str, display: bool = False) -> str | None:
    """``tex`` as cleaned MathML, or None when it is too long or latex2mathml fails on it."""
    from latex2mathml.converter import convert

    if not tex.strip() or len(tex) > MAX_TEX:
        return None
    try:
        mathml = convert(tex, display="block" if display else "inline")
    except Exception:  # (any parse failure of untrusted TeX: shown as its source instead)
        return None
    return clean_mathml(mathml)


def _formula(match: re.Match) -> str:
    display = bool(match["d1"] or match["d2"])
    tex = match["d1"] or match["d2"] or match["i1"] or match["i2"]
    return to_mathml(tex, display) or f"<code>{html.escape(match[0])}</code>"


def markdown_to_html(source: str) -> str:
    """A markdown cell as HTML with every formula as MathML (nbconvert's mistune renderer for
    the rest; formulas are swapped for placeholders first, so markdown never sees their
    ``_`` and ``*``)."""
    from nbconvert.filters.markdown_mistune import markdown2html_mistune

    formulas: list[str] = []

    def hold(text: str) -> str:
        def keep(m):
            formulas.append(_formula(m))
            return f"MATHPLACEHOLDER{len(formulas) - 1}X"
        return MATH.sub(keep, text)

    pieces, last = [], 0
    for m in CODE.finditer(source):
        pieces += [hold(source[last:m.start()]), m[0]]
        last = m.end()
    pieces.append(hold(source[last:]))
    out = markdown2html_mistune("".join(pieces))
    return re.sub(r"MATHPLACEHOLDER(\d+)X", lambda m: formulas[int(m[1])], out)
