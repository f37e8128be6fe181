"""What a feedback page shows of a student's process, as HTML that can run no script.

Everything that came from the student's process is untrusted: printed text, tracebacks and any
rich output a notebook can hold (``text/html``, ``image/svg+xml``, ``application/javascript``,
widget state, ...), whatever its mimetype claims. :func:`.outputs.output_html` turns one
nbformat output into HTML built with these rules: text is escaped into ``<pre>``; HTML is
cleaned by nh3 (the ammonia sanitiser, an allow-list of tags and attributes: no script, style,
event handler, URL, id or class survives); PNG and JPEG images must decode and start with their
magic bytes and are re-encoded; SVG is shown only as an ``<img>`` (a browser runs no script and
loads nothing for an SVG image); LaTeX becomes MathML (:mod:`.mathml`); every other mimetype is
named, not shown.

:func:`script_problems` checks a whole finished page against the same rules (no element that
runs or embeds code, no ``on*`` attribute, no URL but a fragment or an image ``data:`` URL), so
a page is written only when it is script-free. OWASP's XSS prevention cheat sheet is the rule
set: https://cheatsheetseries.owasp.org/cheatsheets/Cross_Site_Scripting_Prevention_Cheat_Sheet.html
"""

from __future__ import annotations

import base64
import binascii
import html
import re
from html.parser import HTMLParser

import nh3

__all__ = ["MAX_OUTPUT_CHARS", "clean_mathml", "clean_student_html", "as_text", "image_html", "pre",
           "script_problems"]

MAX_OUTPUT_CHARS = 200_000  # per output on the page (the runner keeps at most 1 MiB in all)

TEXT_TAGS = {"abbr", "b", "blockquote", "br", "caption", "code", "col", "colgroup", "dd",
             "del", "div", "dl", "dt", "em", "h1", "h2", "h3", "h4", "h5", "h6", "hr", "i",
             "ins", "kbd", "li", "ol", "p", "pre", "q", "s", "samp", "small", "span", "strong",
             "sub", "sup", "table", "tbody", "td", "tfoot", "th", "thead", "tr", "u", "ul", "var"}
TEXT_ATTRIBUTES = {"td": {"colspan", "rowspan"}, "th": {"colspan", "rowspan", "scope"}}

# MathML Core presentation elements (no <annotation-xml>, no <semantics>: the known mutation
# XSS carriers), and the attributes latex2mathml writes that change the layout, never a URL
MATHML_TAGS = {"math", "mrow", "mi", "mn", "mo", "ms", "mtext", "mspace", "msup", "msub",
               "msubsup", "mfrac", "msqrt", "mroot", "mover", "munder", "munderover", "mtable",
               "mtr", "mtd", "mstyle", "mpadded", "mphantom", "menclose", "merror"}
MATHML_ATTRIBUTES = {"math": {"display", "xmlns"}, "*": {
    "mathvariant", "stretchy", "fence", "separator", "accent", "accentunder", "lspace",
    "rspace", "linethickness", "columnalign", "rowalign", "columnspacing", "rowspacing",
    "displaystyle", "scriptlevel", "width", "height", "depth", "minsize", "maxsize",
    "movablelimits", "symmetric", "form", "largeop", "notation", "columnlines", "rowlines",
    "frame"}}

IMAGES = {"image/png": b"\x89PNG\r\n\x1a\n", "image/jpeg": b"\xff\xd8\xff"}
# the order a notebook front end prefers (the richest it can show)
ANSI = re.compile(r"\x1b\[[0-9;?]*[ -/]*[@-~]")


def _clean(text: str, tags: set[str], attributes: dict) -> str:
    return nh3.clean(text[:MAX_OUTPUT_CHARS], tags=tags, attributes=attributes,
                     clean_content_tags={"script", "style"}, url_schemes=set(),
                     strip_comments=True, link_rel=None)


def clean_student_html(text: str) -> str:
    """HTML from a student's output, with text formatting and tables only."""
    return _clean(text, TEXT_TAGS, TEXT_ATTRIBUTES)


def clean_mathml(text: str) -> str:
    """MathML with presentation elements and layout attributes only (no href, no style)."""
    return _clean(text, MATHML_TAGS, MATHML_ATTRIBUTES)


def pre(text: str) -> str:
    return f'<pre class="student-output">{html.escape(ANSI.sub("", text)[:MAX_OUTPUT_CHARS])}</pre>'


def as_text(value) -> str:
    if isinstance(value, list):
        value = "".join(v for v in value if isinstance(v, str))
    return value if isinstance(value, str) else ""


def image_html(mime: str, data) -> str | None:
    """An ``<img>`` of a PNG, JPEG or SVG output, or None when its data is not that image."""
    raw = as_text(data)
    if mime == "image/svg+xml":
        payload = raw.encode()
    else:
        try:
            payload = base64.b64decode("".join(raw.split()), validate=True)
        except (binascii.Error, ValueError):
            return None
        if not payload.startswith(IMAGES[mime]):
            return None
    if len(payload) > 4 * MAX_OUTPUT_CHARS:
        return None
    uri = f"data:{mime};base64,{base64.b64encode(payload).decode()}"
    return f'<img class="student-output" src="{uri}" alt="a figure the code drew">'


# -- the whole page ----------------------------------------------------------------------------
EMBEDDING = {"script", "iframe", "frame", "frameset", "object", "embed", "applet", "base",
             "form", "link", "meta", "portal", "template", "noscript", "foreignobject",
             "annotation-xml", "svg"}
URL_ATTRIBUTES = {"href", "src", "srcset", "action", "formaction", "data", "poster",
                  "background", "xlink:href", "codebase", "cite", "longdesc", "ping"}
IMAGE_URI = re.compile(r"data:image/(png|jpeg|svg\+xml);base64,[A-Za-z0-9+/]*={0,2}")


class _Audit(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.problems: list[str] = []
        self.in_body = True  # (False between <head> and </head>)

    def handle_endtag(self, tag):
        self.in_body |= tag == "head"

    def handle_starttag(self, tag, attrs):
        self.in_body = (self.in_body and tag != "head") or tag == "body"
        # (a parser reads <style> as raw text; inside MathML or SVG a browser does not: the
        # mutation-XSS shape <math><mglyph><style><img onerror=...>)
        if tag in {"style", "mglyph", "malignmark"} and self.in_body:
            self.problems.append(f"<{tag}> in the body")
        if tag in EMBEDDING and not (tag == "meta" and {k for k, _ in attrs} <= {
                "charset", "name", "content"} and not any(
                    k == "name" and v == "refresh" for k, v in attrs)):
            self.problems.append(f"<{tag}>")
        for name, value in attrs:
            value = (value or "").strip()
            if name.startswith("on"):
                self.problems.append(f"{tag} {name}=")
            elif name in URL_ATTRIBUTES and not (
                    value.startswith("#") or (tag == "img" and name == "src"
                                              and IMAGE_URI.fullmatch(value))):
                self.problems.append(f"{tag} {name}={value[:40]!r}")
            elif name == "style" and re.search(r"url\s*\(|expression\s*\(", value, re.I):
                self.problems.append(f"{tag} style={value[:40]!r}")


def script_problems(page: str) -> list[str]:
    """What in ``page`` could run a script or load something: [] for a script-free page."""
    audit = _Audit()
    audit.feed(page)
    audit.close()
    return audit.problems
