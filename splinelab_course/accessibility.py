"""What every page the course writes (decks, feedback pages) adds for WCAG 2.1 AA.

* ``CSS``: code colours with at least 4.5:1 against the code background (criterion 1.4.3:
  the JupyterLab light theme's syntax colours that nbconvert's lab template uses fall short,
  e.g. numbers #080 on #f5f5f5 at 4.26:1; each is darkened to 4.6:1 or more, keeping its hue),
  reveal.js's slide number as white on near-black instead of white on #999 (2.8:1), and no
  transitions or animations when the reader asks for reduced motion
  (``prefers-reduced-motion``, criterion 2.3.3's technique C39).
* ``MATHJAX_CONFIG``: MathJax 2 writes assistive MathML into every formula (the
  ``AssistiveMML`` extension, on in its menu settings), so a screen reader speaks the math
  instead of the glyphs (criterion 1.1.1 / 1.3.1).
* ``DECK_JS`` (decks only; a function of the reveal.js module): reveal.js's single-character
  shortcuts work only with Alt held (criterion 2.1.4: a shortcut on a printable key must be
  remappable to a modifier, or off), the navigation keys as before, and ``?letterKeys=true``
  turns the bare keys back on; reveal.js's print view
  (``deck.html?print-pdf``, every slide laid out one below the other) no longer leaves all
  slides but the first ``hidden`` and ``aria-hidden`` (the attributes of its one-slide view),
  so a screen reader reads every slide there as it is shown (criterion 1.3.1 / 4.1.2).

Contrast ratios are WCAG 2.1's (`splinelab.palette.contrast_ratio`); tests/ui audits the pages
with axe-core.
"""

from __future__ import annotations

__all__ = ["CSS", "DECK_JS", "MATHJAX_CONFIG", "style_tag"]

# JupyterLab light theme syntax colour -> the same hue darkened to >= 4.6:1 on #f5f5f5
SYNTAX_COLOURS = {
    "atom": "#6565bf", "bracket": "#6f6f56", "comment": "#3c7878", "error": "#e00000",
    "hr": "#6f6f6f", "meta": "#a420f7", "number": "#008100", "operator": "#a420f7",
    "quote": "#008000", "variable-3": "#007f4f",
}

CSS = (
    "/* WCAG 2.1 AA (splinelab_course.accessibility) */\n"
    "body, .reveal { "
    + " ".join(f"--jp-mirror-editor-{k}-color: {v};" for k, v in SYNTAX_COLOURS.items())
    + " }\n"
    ".reveal .slide-number { background-color: rgba(0, 0, 0, 0.85); color: #fff; }\n"
    "@media (prefers-reduced-motion: reduce) {\n"
    "  *, *::before, *::after { transition: none !important; animation: none !important;\n"
    "                           scroll-behavior: auto !important; }\n"
    "}\n"
)

MATHJAX_CONFIG = (
    '<script type="text/x-mathjax-config">\n'
    "/* assistive MathML in every formula (the AssistiveMML extension, which the\n"
    "   TeX-AMS_CHTML-full configuration's accessibility menu loads): screen readers speak the\n"
    "   math */\n"
    "MathJax.Hub.Config({menuSettings: {assistiveMML: true}});\n"
    "</script>\n"
)

DECK_JS = """\
function (Reveal) {
  /* WCAG 2.1.4: no shortcut on a bare character key. reveal.js's letter and punctuation keys
     (B . , / V pause, F fullscreen, O overview, S speaker notes, G jump to slide, N P H J K L
     move, ? help) act only with Alt held; arrows, Page Up/Down, Space, Home, End and Escape
     are unchanged. Keys typed into a field pass. ?letterKeys=true in the deck's address (a
     reveal.js option read from the address) brings the bare keys back. */
  var typing = function (el) {
    return el && (el.isContentEditable || /^(input|textarea|select)$/i.test(el.tagName));
  };
  var bare = function (e) {
    return e.key && e.key.length === 1 && e.key !== " " && !e.altKey && !e.ctrlKey && !e.metaKey;
  };
  var letterKeys = function () {
    return Reveal.getConfig && Reveal.getConfig().letterKeys === true;
  };
  ["keydown", "keypress"].forEach(function (type) {
    window.addEventListener(type, function (e) {
      if (bare(e) && !typing(e.target) && !letterKeys()) e.stopImmediatePropagation();
    }, true);
  });
  /* the speaker view forwards every key it gets to the deck as a bare key code
     (postMessage triggerKey, no modifiers, no DOM event): there the character keys (digits,
     letters, punctuation) do nothing either, the navigation keys still move */
  var character = function (code) {
    return (code >= 48 && code <= 90) || (code >= 186 && code <= 222);
  };
  Reveal.registerPlugin({id: "splinelab-keys", init: function (deck) {
    var triggerKey = deck.triggerKey;
    deck.triggerKey = function (code) {
      if (character(code) && !letterKeys()) return;
      return triggerKey.apply(this, arguments);
    };
  }});

  /* the print view shows every slide: none stays hidden from assistive technology (reveal.js
     may call this before or after its initialize: Reveal.on works in both, not the rest) */
  if (!/print-pdf/i.test(window.location.search)) return;
  var unhide = function () {
    if (!document.querySelector(".reveal .pdf-page")) return;
    document.querySelectorAll(".reveal .slides section").forEach(function (s) {
      s.removeAttribute("hidden");
      s.removeAttribute("aria-hidden");
    });
  };
  unhide();
  Reveal.on("pdf-ready", unhide);
}
"""


def style_tag() -> str:
    """``CSS`` as a ``<style>`` element, for a page's head."""
    return f'<style type="text/css">\n{CSS}</style>\n'
