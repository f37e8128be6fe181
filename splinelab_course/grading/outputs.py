"""One nbformat output of a student's notebook as HTML that runs no script.

The rules are :mod:`.safe_html`'s (escaped text, nh3-cleaned HTML, re-encoded images, SVG only
as an image) and :mod:`.mathml`'s (LaTeX as cleaned MathML); the first mimetype of
:data:`PREFERENCE` an output carries is shown, any other is named, not shown.
"""

from __future__ import annotations

import html

from .mathml import to_mathml
from .safe_html import as_text, clean_student_html, image_html, pre

PREFERENCE = ["image/png", "image/jpeg", "image/svg+xml", "text/html", "text/latex",
              "text/markdown", "text/plain"]


def output_html(output: dict) -> str:
    """One nbformat output as script-free HTML (see the module docstring)."""
    kind = output.get("output_type")
    if kind == "stream":
        return pre(as_text(output.get("text")))
    if kind == "error":
        return pre("\n".join(as_text(line) for line in output.get("traceback") or [])
                   or f"{as_text(output.get('ename'))}: {as_text(output.get('evalue'))}")
    data = output.get("data") if isinstance(output.get("data"), dict) else {}
    for mime in PREFERENCE:
        if mime not in data:
            continue
        if mime.startswith("image/"):
            shown = image_html(mime, data[mime])
        elif mime == "text/html":
            shown = f'<div class="student-output">{clean_student_html(as_text(data[mime]))}</div>'
        elif mime == "text/latex":
            shown = to_mathml(as_text(data[mime]).strip().strip("$"), display=True)
        else:
            shown = pre(as_text(data[mime]))
        if shown:
            return shown
    names = ", ".join(sorted(html.escape(str(m)[:60]) for m in data)[:5]) or "nothing"
    return f'<p class="student-output">(an output of type {names} is not shown here)</p>'
