"""`make lab` installs everything a lesson or a released exercise imports.

The imports are parsed from the sources (lessons/src/*.py, exercises/src/*.py, IPython magics
skipped); each top-level module must be the standard library, splinelab itself, or provided
by a distribution that installing ``splinelab[lab]`` brings in: the base dependencies and the
``lab`` extra from pyproject.toml, and what those require in turn (read from the installed
distributions' metadata). A lesson importing scipy or nbgrader while the extra lacked it
stopped with ModuleNotFoundError for a student who ran only `make lab`.
"""

from __future__ import annotations

import ast
import re
import sys
from importlib import metadata
from pathlib import Path

import lesson_sources
import pytest

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    tomllib = pytest.importorskip("tomli")

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sorted((ROOT / "lessons" / "src").glob("[0-9][0-9]_*.py")) + \
    sorted((ROOT / "exercises" / "src").glob("*.py"))
REQ_NAME = re.compile(r"^\s*([A-Za-z0-9][A-Za-z0-9._-]*)")


def canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def lab_requirements() -> list[str]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    return [*project["dependencies"], *project["optional-dependencies"]["lab"]]


def closure(requirements: list[str]) -> set[str]:
    """Distributions installed by these requirements, following the installed metadata
    (requirements behind an extra marker are not followed)."""
    seen: set[str] = set()
    todo = [REQ_NAME.match(r).group(1) for r in requirements]
    while todo:
        name = canonical(todo.pop())
        if name in seen:
            continue
        seen.add(name)
        try:
            requires = metadata.requires(name) or []
        except metadata.PackageNotFoundError:
            continue
        for req in requires:
            if "extra ==" in req.replace("extra==", "extra =="):
                continue
            todo.append(REQ_NAME.match(req).group(1))
    return seen


def imports(path: Path) -> set[str]:
    """Top-level modules imported by the code cells of a percent source."""
    found = set()
    for is_md, _, text in lesson_sources.cells(path):
        if is_md:
            continue
        code = "\n".join("" if line.lstrip().startswith(("%", "!")) else line
                         for line in text.splitlines())
        for node in ast.walk(ast.parse(code, str(path))):
            if isinstance(node, ast.Import):
                found.update(a.name.split(".")[0] for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                found.add(node.module.split(".")[0])
    return found


def test_closure_follows_requirements():
    """The resolver this test relies on: jupyterlab brings ipykernel, which brings IPython."""
    got = closure(["jupyterlab>=4"])
    assert {"jupyterlab", "ipykernel", "ipython"} <= got
    assert "scipy" not in got and "pytest" not in got


def test_lab_extra_names_what_the_lessons_need():
    names = {canonical(REQ_NAME.match(r).group(1)) for r in lab_requirements()}
    assert {"jupyterlab", "ipywidgets", "ipympl", "matplotlib", "scipy", "nbgrader",
            "jupyterlab-rise"} <= names


@pytest.mark.parametrize("path", SOURCES, ids=[f"{p.parent.parent.name}/{p.stem}"
                                               for p in SOURCES])
def test_every_import_is_installed_by_the_lab_extra(path):
    allowed = closure(lab_requirements())
    providers = metadata.packages_distributions()
    missing = []
    for module in sorted(imports(path)):
        if module in sys.stdlib_module_names or module == "splinelab":
            continue
        dists = {canonical(d) for d in providers.get(module, [])}
        if not dists & allowed:
            missing.append(f"{module} (from {', '.join(sorted(dists)) or 'no installed package'})")
    assert not missing, (f"{path.name} imports what `make lab` does not install: {missing}; "
                         "add the distribution to the lab extra in pyproject.toml")
