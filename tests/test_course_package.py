"""The course tooling is a package with a structure a maintainer can see (splinelab_course/).

Read from the source with ``ast``, not by importing: no module edits ``sys.path`` to find a
sibling, no import circle between its modules, project imports sit at the top of a module
(the exceptions are named here with their reason), and the sandbox the student's code runs in
loads only the standard library at import (nothing of the grader).
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "splinelab_course"
# imports inside a function, each with its reason
LATE_IMPORTS = {
    # the command line imports only the command asked for (nbgrader and nbconvert are slow)
    "splinelab_course.__main__",
    # the jail server is an isolated interpreter (-I) that learns the package's root first
    "splinelab_course.grading.sandbox.jail",
}
# the isolated jail server is told where the packages are (it sets sys.path); the runner only
# reads sys.path (the roots it may read from); nothing else touches it
SYS_PATH_ALLOWED = {"splinelab_course.grading.sandbox.jail",
                    "splinelab_course.grading.sandbox.runner"}


def modules() -> dict[str, Path]:
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(ROOT).with_suffix("")
        parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
        out[".".join(parts)] = path
    return out


def project_imports(name: str, tree: ast.Module, top_only: bool) -> set[str]:
    """The splinelab_course modules that module ``name`` imports (at the top, or anywhere)."""
    package = name if (PACKAGE / "/".join(name.split(".")[1:]) / "__init__.py").exists() \
        or name == "splinelab_course" else name.rsplit(".", 1)[0]
    nodes = tree.body if top_only else list(ast.walk(tree))
    found = set()
    for node in nodes:
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.startswith("splinelab_course"):
                found.add(target)
                found |= {f"{target}.{a.name}" for a in node.names}
        elif isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.startswith("splinelab_course")}
    return found & set(modules())


def test_no_sys_path_edits():
    """Nor the deployment's Python (deploy/one-machine/jupyterhub_config.py imports the
    package's hub modules)."""
    deployment = {str(p.relative_to(ROOT)): p for p in sorted((ROOT / "deploy").rglob("*.py"))
                  if "node_modules" not in p.parts}
    assert "deploy/one-machine/jupyterhub_config.py" in deployment
    offenders = []
    for name, path in {**modules(), **deployment}.items():
        if name in SYS_PATH_ALLOWED:
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Attribute) and node.attr == "path" and \
                    isinstance(node.value, ast.Name) and node.value.id == "sys":
                offenders.append(f"{name}:{node.lineno}")
    assert offenders == []


def find_cycle(graph: dict[str, set[str]]) -> list[str]:
    """One import circle of ``graph`` (module -> the modules it imports), or []."""
    state: dict[str, int] = {}
    cycle: list[str] = []

    def visit(node, stack):
        state[node] = 1
        for nxt in graph[node]:
            if state.get(nxt) == 1:
                cycle.extend(stack[stack.index(nxt):] + [nxt])
                return True
            if state.get(nxt) is None and visit(nxt, stack + [nxt]):
                return True
        state[node] = 2
        return False

    for start in graph:
        if state.get(start) is None and visit(start, [start]):
            break
    return cycle


def test_no_import_circle():
    graph = {name: project_imports(name, ast.parse(path.read_text()), top_only=False) - {name}
             for name, path in modules().items()}
    # a package's __init__ is imported by its modules; it imports none of them here
    for name in graph:
        graph[name] = {t for t in graph[name] if not name.startswith(t + ".")}
    assert find_cycle(graph) == []


def test_the_import_reader_and_cycle_finder_can_fail():
    """Relative imports resolve to the modules they name, and a circle is found."""
    tree = ast.parse("from .sandbox import wire\nfrom ..layout import Course\n")
    assert project_imports("splinelab_course.grading.judge", tree, top_only=True) == {
        "splinelab_course.grading.sandbox", "splinelab_course.grading.sandbox.wire",
        "splinelab_course.layout"}
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) == []


def test_project_imports_sit_at_the_top():
    late = {}
    for name, path in modules().items():
        tree = ast.parse(path.read_text())
        inner = project_imports(name, tree, top_only=False) - project_imports(
            name, tree, top_only=True)
        if inner and name not in LATE_IMPORTS:
            late[name] = sorted(inner)
    assert late == {}


def test_sandbox_loads_only_the_standard_library():
    """At import; numpy, SymPy and splinelab load only when an answer of that kind is encoded
    (in the student's process) or decoded (in the judge)."""
    allowed = set(sys.stdlib_module_names) | {"splinelab_course"}
    for path in sorted((PACKAGE / "grading" / "sandbox").glob("*.py")):
        for node in ast.parse(path.read_text()).body:
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module] if isinstance(node, ast.ImportFrom) and not node.level else []
            for n in names:
                assert n.split(".")[0] in allowed, f"{path.name} imports {n}"


@pytest.mark.parametrize("command", ["lessons", "student", "slides", "deck-fit", "autograde",
                                     "hub"])
def test_every_command_has_help(command):
    res = subprocess.run([sys.executable, "-m", "splinelab_course", command, "--help"],
                         capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert res.returncode == 0 and "usage" in res.stdout.lower(), res.stdout + res.stderr


def test_unknown_command_is_refused_with_the_list():
    res = subprocess.run([sys.executable, "-m", "splinelab_course", "grade-everything"],
                         capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert res.returncode == 2 and "autograde" in res.stderr
