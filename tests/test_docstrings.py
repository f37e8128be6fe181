"""Every public callable of splinelab's public modules carries numpydoc sections.

A function or class named in a public module's ``__all__`` needs an ``Examples`` section
with at least one ``>>>`` line (the examples run as doctests: ``pytest --doctest-modules
splinelab``), ``Parameters`` when it takes arguments, ``Returns`` when it is a function,
and ``Raises`` when its own code raises. Widgets and plot are display code and are not
covered.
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
]

def public_callables(module_name):
    module = importlib.import_module(module_name)
    for name in getattr(module, "__all__", ()):
        obj = getattr(module, name)
        if inspect.ismodule(obj) or not callable(obj):
            continue
        if getattr(obj, "__module__", "").startswith("splinelab"):
            yield f"{module_name}.{name}", obj


def _raises(obj) -> bool:
    target = obj.__init__ if inspect.isclass(obj) else obj
    try:
        source = inspect.getsource(target)
    except (OSError, TypeError):
        return False
    body = source.split('"""', 2)[-1] if source.count('"""') >= 2 else source
    return "raise " in body


def missing_sections(obj) -> set[str]:
    doc = inspect.getdoc(obj) or ""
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
