"""Every public callable of splinelab's public modules carries numpydoc sections.

A function or class named in a public module's ``__all__`` needs an ``Examples`` section
with at least one ``>>>`` line (the examples run as doctests: ``pytest --doctest-modules
splinelab``), ``Parameters`` when it takes arguments, ``Returns`` when it is a function,
and ``Raises`` when its own code raises. The same holds for every public method of those
classes (classmethods and staticmethods included); a public property needs a docstring.
Widgets and plot are display code and are not covered.
"""

from __future__ import annotations

import importlib
import inspect
import re

import pytest

SECTION = re.compile(r"^(Parameters|Returns|Yields|Raises|Examples)\n-{3,}$", re.M)

MODULES = [
    "splinelab.ops", "splinelab.geometry", "splinelab.curves", "splinelab.curves.analytic",
    "splinelab.basis", "splinelab.circle_approx", "splinelab.continuity", "splinelab.lesson",
    "splinelab.fit", "splinelab.surfaces", "splinelab.symbolic", "splinelab.mesh",
    "splinelab", "splinelab.mesh.representations",
]

# classes whose methods are not yet documented to the standard above, by module (empty:
# every public method is documented; a module may only be listed while it is converted)
PENDING_METHODS: set[str] = set()

def public_callables(module_name):
    module = importlib.import_module(module_name)
    for name in getattr(module, "__all__", ()):
        obj = getattr(module, name)
        if inspect.ismodule(obj) or not callable(obj):
            continue
        if getattr(obj, "__module__", "").startswith("splinelab"):
            yield f"{module_name}.{name}", obj


def public_classes():
    seen = {}
    for module_name in MODULES:
        for _, obj in public_callables(module_name):
            if inspect.isclass(obj):
                seen[f"{obj.__module__}.{obj.__qualname__}"] = obj
    return seen


def public_methods(cls):
    """(name, function or property) of the public methods and properties ``cls`` defines."""
    for attr, raw in vars(cls).items():
        if attr.startswith("_"):
            continue
        if isinstance(raw, property):
            yield attr, raw
            continue
        fn = raw.__func__ if isinstance(raw, (classmethod, staticmethod)) else raw
        if inspect.isfunction(fn):
            yield attr, fn


def _doc(cls, attr, obj) -> str:
    """The docstring of ``obj``, or of the member it overrides (an override without a
    docstring inherits its parent's, as inspect.getdoc and Sphinx do)."""
    own = (obj.__doc__ or "").strip()
    if own:
        return inspect.cleandoc(obj.__doc__)
    for base in cls.__mro__[1:]:
        raw = vars(base).get(attr)
        if raw is None:
            continue
        raw = raw.__func__ if isinstance(raw, (classmethod, staticmethod)) else raw
        if (raw.__doc__ or "").strip():
            return inspect.cleandoc(raw.__doc__)
    return ""


def method_gaps(cls) -> dict[str, list[str]]:
    gaps = {}
    for attr, obj in public_methods(cls):
        doc = _doc(cls, attr, obj)
        if isinstance(obj, property):
            missing = set() if doc else {"docstring"}
        else:
            missing = missing_sections(obj, doc)
        if missing:
            gaps[f"{cls.__module__}.{cls.__qualname__}.{attr}"] = sorted(missing)
    return gaps


def _raises(obj) -> bool:
    target = obj.__init__ if inspect.isclass(obj) else obj
    try:
        source = inspect.getsource(target)
    except (OSError, TypeError):
        return False
    body = source.split('"""', 2)[-1] if source.count('"""') >= 2 else source
    return "raise " in body


def missing_sections(obj, doc: str | None = None) -> set[str]:
    doc = (inspect.getdoc(obj) or "") if doc is None else doc
    have = set(SECTION.findall(doc))
    need = {"Examples"}
    try:
        params = [p for p in inspect.signature(obj).parameters if p not in ("self", "cls")]
    except (TypeError, ValueError):
        params = []
    if params:
        need.add("Parameters")
    if not inspect.isclass(obj):
        need.add("Returns")
    if _raises(obj):
        need.add("Raises")
    missing = need - have - ({"Returns"} if "Yields" in have else set())
    if "Examples" in have and ">>>" not in doc.split("Examples", 1)[1]:
        missing.add("Examples (no >>> line)")
    return missing


@pytest.mark.parametrize("module_name", MODULES)
def test_public_callables_have_numpydoc_sections(module_name):
    gaps = {name: sorted(missing_sections(obj)) for name, obj in public_callables(module_name)}
    gaps = {k: v for k, v in gaps.items() if v}
    assert not gaps, "\n".join(f"{k}: missing {', '.join(v)}" for k, v in gaps.items())


CLASSES = public_classes()


@pytest.mark.parametrize("name", sorted(n for n, c in CLASSES.items()
                                        if c.__module__ not in PENDING_METHODS))
def test_public_methods_have_numpydoc_sections(name):
    gaps = method_gaps(CLASSES[name])
    assert not gaps, "\n".join(f"{k}: missing {', '.join(v)}" for k, v in gaps.items())


def test_pending_modules_still_have_gaps():
    # a module whose methods are all documented leaves PENDING_METHODS (the list shrinks)
    done = {c.__module__ for c in CLASSES.values()} - {
        c.__module__ for c in CLASSES.values() if method_gaps(c)}
    assert not (done & PENDING_METHODS), f"documented now: {sorted(done & PENDING_METHODS)}"


def test_the_checker_sees_a_missing_section():
    def documented(x):
        """One line.

        Parameters
        ----------
        x : float

        Returns
        -------
        float

        Examples
        --------
        >>> documented(1.0)
        1.0
        """
        return x

    def bare(x):
        """One line, no sections."""
        if x < 0:
            raise ValueError("x")
        return x

    assert missing_sections(documented) == set()
    assert missing_sections(bare) == {"Parameters", "Returns", "Raises", "Examples"}

    class Shape:
        @property
        def size(self):
            return 1

        def grow(self, k):
            """One line."""
            return k

    assert method_gaps(Shape) == {
        f"{__name__}.test_the_checker_sees_a_missing_section.<locals>.Shape.size": ["docstring"],
        f"{__name__}.test_the_checker_sees_a_missing_section.<locals>.Shape.grow":
            ["Examples", "Parameters", "Returns"]}
