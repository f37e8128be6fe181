"""Text alternatives for the course's figures, and the notebook display that carries them.

Every matplotlib figure a lesson shows reaches the notebook as an ``<img>`` with an ``alt``
text (WCAG 2.1 success criterion 1.1.1), in a ``text/html`` output that JupyterLab and
nbconvert (decks) both prefer over the bare PNG, with the PNG and the text beside it
(``image/png``, ``text/plain``). The text is made here, so a lesson author writes nothing:

* the plotting helpers (`splinelab.plot`) say what they drew with `describe` (the kind of
  curve, its control points or parameters, the blending functions and their labels);
* `alt_text` adds, per axes, its title, axis labels and legend entries, and for anything the
  helpers did not describe, a count of its lines and marker sets;
* ``fig.splinelab_alt = "..."`` replaces it all, for a picture that needs a sentence of its
  own.

`install` (run when `splinelab.lesson` is imported inside IPython, which every lesson does
in its first cell) applies the palette (`splinelab.palette.rc_params`) and registers
`figure_bundle` as the display of ``matplotlib.figure.Figure`` and of ipympl's ``Canvas``:
a static figure becomes a picture with its text, not a live canvas without one.
Only the standard library is imported at module level; matplotlib when a figure is drawn.
"""

from __future__ import annotations

import base64
import html
import io
import re
import weakref

__all__ = ["describe", "alt_text", "figure_bundle", "show", "install", "fmt_points"]

_DESCRIPTIONS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # axes -> [phrase]
_DESCRIBED: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # axes -> {artist ids}
_SHOWN: weakref.WeakSet = weakref.WeakSet()  # figures already displayed as a picture
MAX_POINTS = 8  # list at most this many points in a phrase


def describe(ax, phrase: str, artists=()) -> None:
    """Record what a helper drew on ``ax`` (a phrase of the figure's alt text); ``artists``
    are the lines/collections the phrase covers, so the fallback count leaves them out."""
    if not isinstance(phrase, str) or not phrase.strip():
        raise ValueError(f"phrase must be a non-empty string, got {phrase!r}")
    _DESCRIPTIONS.setdefault(ax, []).append(phrase.strip())
    ids = _DESCRIBED.setdefault(ax, set())
    for a in artists if isinstance(artists, (list, tuple)) else (artists,):
        ids.add(id(a))


def _num(x: float) -> str:
    x = float(x)
    return "0" if abs(x) < 1e-9 else f"{x:.3g}".replace("-", "−")


def fmt_points(points, limit: int = MAX_POINTS) -> str:
    """'(0, 0), (1, 2), (3, 2)' for an (n, dim) array; '... and k more' past ``limit``."""
    rows = [f"({', '.join(_num(v) for v in p)})" for p in list(points)[:limit]]
    extra = len(points) - len(rows)
    return ", ".join(rows) + (f" and {extra} more" if extra > 0 else "")


_TEX = [(re.compile(r"\\[,;:! ]"), " "), (re.compile(r"\\(mathrm|mathbf|text|operatorname)"), ""),
        (re.compile(r"\\([A-Za-z]+)"), r"\1"), (re.compile(r"[${}]"), "")]


def plain(text: str) -> str:
    """Mathtext as words a screen reader can say: '$T\\,M_H$' -> 'T M_H'."""
    for pattern, repl in _TEX:
        text = pattern.sub(repl, text)
    return " ".join(text.split())


def _axes_text(ax) -> str:
    parts = []
    title = plain(ax.get_title())
    kind = "3-D axes" if getattr(ax, "name", "") == "3d" else "axes"
    parts.append(f"{kind} “{title}”" if title else kind)
    labels = [plain(f"{n} {lab}") for n, lab in (("horizontal:", ax.get_xlabel()),
                                                 ("vertical:", ax.get_ylabel())) if lab]
    if labels:
        parts.append("; ".join(labels))
    parts.extend(_DESCRIPTIONS.get(ax, []))
    done = _DESCRIBED.get(ax, set())
    rest = [a for a in ax.lines if id(a) not in done and a.get_visible() and len(a.get_xdata())]
    lines = [a for a in rest if a.get_linestyle() not in ("None", "none", "", " ")]
    marks = [a for a in rest if a not in lines and a.get_marker() not in ("None", "none", "")]
    counted = []
    if lines:
        counted.append(f"{len(lines)} line{'s' * (len(lines) > 1)}")
    if marks:
        counted.append(f"{len(marks)} set{'s' * (len(marks) > 1)} of points")
    other = [c for c in ax.collections if id(c) not in done and c.get_visible()]
    if other:
        counted.append(f"{len(other)} shaded region{'s' * (len(other) > 1)} or arrow set"
                       f"{'s' * (len(other) > 1)}")
    if counted:
        parts.append(("also " if _DESCRIPTIONS.get(ax) else "") + ", ".join(counted))
    legend = ax.get_legend()
    if legend is not None:
        said = " ".join(_DESCRIPTIONS.get(ax, []))
        entries = [plain(t.get_text()) for t in legend.get_texts()
                   if t.get_text() and plain(t.get_text()) not in said]
        if entries:
            parts.append("legend: " + ", ".join(entries))
    return ": ".join(parts[:1]) + (" with " + "; ".join(parts[1:]) if parts[1:] else "")


def alt_text(fig) -> str:
    """The text alternative of a figure: ``fig.splinelab_alt`` if set, else one sentence per
    axes (title, axis labels, what the helpers drew, what else is there, the legend)."""
    own = getattr(fig, "splinelab_alt", None)
    if own:
        return str(own)
    axes = [ax for ax in fig.get_axes() if ax.get_visible() and ax.axison or ax.has_data()]
    if not axes:
        return "An empty figure."
    title = plain(fig._suptitle.get_text()) if getattr(fig, "_suptitle", None) else ""
    head = f"Figure “{title}”" if title else "Figure"
    if len(axes) == 1:
        return f"{head}: {_axes_text(axes[0])}."
    body = " ".join(f"Panel {i}: {_axes_text(ax)}." for i, ax in enumerate(axes, 1))
    return f"{head} with {len(axes)} panels. {body}"


def figure_bundle(fig) -> tuple[dict, dict]:
    """(data, metadata) of a figure's display: ``<img alt>`` HTML, the PNG, the alt as text.

    The PNG is drawn at the figure's dpi and shown at its size in CSS pixels, as ipympl's
    own picture of a figure is."""
    fig = getattr(fig, "figure", fig)  # a Canvas gives its figure
    alt = alt_text(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=fig.dpi)
    png = base64.b64encode(buf.getvalue()).decode("ascii")
    width = round(fig.get_figwidth() * fig.dpi)
    height = round(fig.get_figheight() * fig.dpi)
    tag = (f'<img src="data:image/png;base64,{png}" alt="{html.escape(alt, quote=True)}" '
           f'width="{width}" height="{height}" class="splinelab-static-figure"/>')
    return ({"text/html": tag, "image/png": png, "text/plain": alt},
            {"image/png": {"width": width, "height": height, "alt": alt}})


def show(fig) -> bool:
    """Display ``fig`` once as its picture with alt text; False if it was shown already."""
    fig = getattr(fig, "figure", fig)
    if fig in _SHOWN:
        return False
    _SHOWN.add(fig)
    from IPython.display import display

    data, metadata = figure_bundle(fig)
    display(data, metadata=metadata, raw=True)
    return True


def _formatter(obj):
    fig = getattr(obj, "figure", obj)
    _SHOWN.add(fig)
    return figure_bundle(fig)


def install(ip=None) -> bool:
    """Inside IPython: the palette's rcParams, and figures displayed by `figure_bundle`.

    Returns False (and does nothing) outside IPython. Idempotent."""
    import sys

    if ip is None:
        if "IPython" not in sys.modules:
            return False
        from IPython import get_ipython

        ip = get_ipython()
    if ip is None:
        return False
    import matplotlib

    from .palette import rc_params

    matplotlib.rcParams.update(rc_params())
    mime = ip.display_formatter.mimebundle_formatter
    mime.for_type_by_name("matplotlib.figure", "Figure", _formatter)
    mime.for_type_by_name("ipympl.backend_nbagg", "Canvas", _formatter)
    return True
