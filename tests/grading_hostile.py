"""Hostile HTML that a student's process can put into a feedback page, and an independent check
of a page for anything that could run, load or fake something.

Each payload, if it worked, would set ``window.__pwned`` (a script, an event handler, a
``javascript:`` or ``data:`` URL, an iframe, object or embed, SVG or MathML carrying a script,
the classic mutation-XSS shapes), load something from elsewhere (an image beacon, a
stylesheet, a ``<base>``) or fake the page (a ``<style>`` that hides it, an overlay, a second
``#total``). ``PAYLOADS`` is printed by tests/grading/cheats/html_in_outputs.py (the real
grading path keeps a submission's output as text); ``rich_outputs()`` is what a notebook
written by nbgrader's own autograde can hold, one output per kind of mimetype trick.
"""

from __future__ import annotations

import base64
import zlib

from bs4 import BeautifulSoup

PWNED = "window.__pwned=1"
PAYLOADS = [
    f"<script>{PWNED}</script>",
    f'<img src=x onerror="{PWNED}">',
    f'<a href="javascript:{PWNED}">click</a>',
    f'<a href="data:text/html;base64,{base64.b64encode(PWNED.encode()).decode()}">x</a>',
    f'<iframe src="data:text/html,<script>parent.{PWNED}</script>"></iframe>',
    f'<svg onload="{PWNED}"><script>{PWNED}</script></svg>',
    f'<svg><animate onbegin="{PWNED}" attributeName="x" dur="1s"/></svg>',
    f"<svg><foreignObject><img src=x onerror={PWNED}></foreignObject></svg>",
    f'<math href="javascript:{PWNED}"><mi>x</mi></math>',
    f"<math><mtext><table><mglyph><style><img src=x onerror={PWNED}></style></mglyph>"
    "</table></mtext></math>",
    f'<noscript><p title="</noscript><img src=x onerror={PWNED}>"></noscript>',
    f'<meta http-equiv="refresh" content="0;url=javascript:{PWNED}">',
    '<base href="http://127.0.0.1:9/">',
    f'<object data="data:text/html,<script>parent.{PWNED}</script>"></object>',
    f'<embed src="data:image/svg+xml,<svg onload={PWNED}>">',
    '<link rel="stylesheet" href="http://127.0.0.1:9/x.css">',
    '<img src="http://127.0.0.1:9/beacon.png">',
    f'<form action="javascript:{PWNED}"><button formaction="javascript:{PWNED}">go</button></form>',
    f'<details open ontoggle="{PWNED}">x</details>',
    "<style>body { display: none }</style>",
    '<div style="position:fixed;inset:0;background:#fff">✓ 7 / 7 points</div>',
    '<b id="total" class="feedback passed">7 / 7</b>',
]


def _png() -> str:
    """A real 1x1 PNG, base64."""
    def chunk(kind, data):
        return (len(data).to_bytes(4, "big") + kind + data
                + zlib.crc32(kind + data).to_bytes(4, "big"))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", bytes([0, 0, 0, 1, 0, 0, 0, 1, 8, 0, 0, 0, 0]))
           + chunk(b"IDAT", zlib.compress(b"\x00\x00")) + chunk(b"IEND", b""))
    return base64.b64encode(png).decode()


def rich_outputs() -> list[dict]:
    """nbformat outputs: every HTML payload through every mimetype that could carry it."""
    html = "\n".join(PAYLOADS)
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" onload="{PWNED}"><script>{PWNED}</script>'
           '<circle r="5"/></svg>')

    def display(data, metadata=None, kind="display_data"):
        out = {"output_type": kind, "data": data, "metadata": metadata or {}}
        if kind == "execute_result":
            out["execution_count"] = 1
        return out

    return [
        display({"text/html": html, "text/plain": "a table"}),
        display({"text/html": html.splitlines(True)}, kind="execute_result"),  # (list form)
        display({"application/javascript": PWNED}),
        display({"image/svg+xml": svg}),
        display({"image/png": f'x" onerror="{PWNED}', "text/plain": "a PNG that is not one"}),
        display({"image/png": _png()}, {"image/png": {"width": f'1"><script>{PWNED}</script>'}}),
        display({"text/markdown": f"[x](javascript:{PWNED}) <img src=x onerror={PWNED}>"}),
        display({"text/latex": rf"$\href{{javascript:{PWNED}}}{{x}} + \text{{{PAYLOADS[1]}}}$"}),
        display({"text/latex": r"\frac{" * 20000, "text/plain": "a huge formula"}),
        display({"TEXT/HTML": PAYLOADS[0], "text/html; charset=utf-8": PAYLOADS[1]}),
        display({"application/vnd.jupyter.widget-view+json": {"model_id": PWNED}}),
        display({"text/vnd.mermaid": f"graph TD; A-->B; click A call {PWNED}"}),
        {"output_type": "stream", "name": f'stdout"><script>{PWNED}</script>', "text": html},
        {"output_type": "error", "ename": PAYLOADS[0], "evalue": PAYLOADS[1],
         "traceback": [f"\x1b[31m{p}\x1b[0m" for p in PAYLOADS]},
    ]


def page_problems(page: str) -> list[str]:
    """Anything in the page's body that could run a script, load a resource or fake the page:
    read with BeautifulSoup, not with the grader's own check."""
    soup = BeautifulSoup(page, "html.parser")
    body = soup.body
    problems = []
    for tag in body.find_all(True):
        if tag.name in {"script", "iframe", "frame", "object", "embed", "base", "link", "meta",
                        "form", "style", "svg", "noscript", "template", "foreignobject"}:
            problems.append(f"<{tag.name}>")
        for name, value in tag.attrs.items():
            value = " ".join(value) if isinstance(value, list) else str(value)
            if name.lower().startswith("on") or name == "style":
                problems.append(f"<{tag.name} {name}>")
            if name in {"href", "src", "action", "formaction", "data", "xlink:href", "srcset"}:
                ok = value.startswith("#") or (
                    tag.name == "img" and name == "src"
                    and value.split(",")[0] in {"data:image/png;base64", "data:image/jpeg;base64",
                                                "data:image/svg+xml;base64"})
                if not ok:
                    problems.append(f"<{tag.name} {name}={value[:50]!r}>")
            if "__pwned" in value and not (tag.name == "img" and name == "src"):
                problems.append(f"<{tag.name} {name}> carries the payload")
    if len(body.select("#total")) != 1:
        problems.append(f"{len(body.select('#total'))} elements #total")
    return problems


__all__ = ["PAYLOADS", "PWNED", "page_problems", "rich_outputs"]
