"""The student and the instructor edition of the course, from one source.

    python -m splinelab_course student [--out build/course]

writes the student's course root, the folder ``make lab`` serves::

    build/course/NN_topic.ipynb                       every lesson, student edition
    build/course/exercises/<a>/<a>.ipynb              every exercise, as released to students

The student edition of a lesson (``notebooks.student_edition``) has no speaker notes, no cell
tagged ``instructor`` and the code of its ``check`` cells collapsed; the exercises are
nbgrader's released versions (solutions replaced by stubs, hidden tests removed), made with
nbgrader's own ``generate_assignment`` preprocessors in this one process (``make release``
runs the same steps per assignment through the gradebook and writes identical notebooks).
Nothing from ``lessons/src``, ``exercises/source`` or ``exercises/src`` is copied.

A rebuild never overwrites a student's work: ``.edition.json`` in the root records a hash of
every file's content as written (for a notebook: its cells' types and sources, so running it,
saving outputs or JupyterLab touching its metadata does not count as editing); a file is
(re)written only if it is missing or untouched, and an edited file is kept and reported.

The instructor edition is the full notebooks in ``lessons/`` (speaker notes included) presented
with RISE (``make lab-instructor``), and the decks of ``make slides`` (speaker view: ``s``).
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import json
import sys
from pathlib import Path

import nbformat

from . import lessons, notebooks
from .layout import BUILD, EXERCISES, LESSONS, Course

DEFAULT_OUT = BUILD / "course"
MANIFEST = ".edition.json"


def for_this_kernel(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """The notebook's ``language_info`` as the student's kernel (ipykernel on this Python) will
    report it: JupyterLab writes the kernel's value into the notebook when it starts, and a
    different value would mark an untouched lesson modified (and autosave it)."""
    from ipykernel.ipkernel import IPythonKernel  # (the lab's kernel; not needed to grade)

    nb.metadata["language_info"] = copy.deepcopy(IPythonKernel.language_info)
    return nb


def student_lessons(folder: Path = LESSONS) -> dict[str, str]:
    """{relative path in the course root: notebook text} for every lesson in ``folder``."""
    return {f"{src.stem}.ipynb": notebooks.render(for_this_kernel(notebooks.student_edition(
        notebooks.read_source(src)))) for src in lessons.sources(folder)}


def release_notebook(nb: nbformat.NotebookNode, config=None) -> nbformat.NotebookNode:
    """The student version of an instructor notebook: nbgrader's generate_assignment
    preprocessors in their order, minus SaveCells (the gradebook is the instructor's)."""
    from nbgrader.converters import GenerateAssignment
    from nbgrader.preprocessors import SaveCells

    resources = {"nbgrader": {"notebook": "notebook", "assignment": "assignment"}}
    nb = copy.deepcopy(nb)
    for cls in GenerateAssignment.class_traits()["preprocessors"].default():
        if cls is SaveCells:
            continue
        nb, resources = cls(config=config).preprocess(nb, resources)
    return nb


def released_exercises(course: Path = EXERCISES) -> dict[str, str]:
    """{relative path in the course root: notebook text} for every released exercise."""
    layout = Course(course)
    config = layout.nbgrader_config()
    out = {}
    for a in layout.assignments():
        source = nbformat.read(layout.source(a), as_version=4)
        out[f"exercises/{a}/{a}.ipynb"] = notebooks.render(
            for_this_kernel(release_notebook(source, config)))
    return out


def _digest(rel: str, data: str | bytes) -> str:
    """Hash of what a student could have edited: a notebook's cell types, sources and tags
    (not outputs, execution counts or other metadata); any other file's bytes."""
    text = data.decode("utf-8", errors="replace") if isinstance(data, bytes) else data
    if rel.endswith(".ipynb"):
        try:
            cells = json.loads(text)["cells"]
            text = json.dumps([[c.get("cell_type"), "".join(c.get("source", "")),
                                c.get("metadata", {}).get("tags", [])] for c in cells])
        except (ValueError, KeyError, TypeError):
            pass  # not a readable notebook: compare the bytes
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def install(files: dict[str, str], out: Path) -> dict[str, list[str]]:
    """Write files into out, keeping every file a student has changed since it was written.

    Returns {"written": [...], "kept": [...], "unchanged": [...]} (relative paths)."""
    out.mkdir(parents=True, exist_ok=True)
    manifest_path = out / MANIFEST
    manifest = json.loads(manifest_path.read_text()) if manifest_path.exists() else {}
    report: dict[str, list[str]] = {"written": [], "kept": [], "unchanged": []}
    for rel, text in sorted(files.items()):
        target = out / rel
        new = _digest(rel, text)
        if target.exists():
            current = _digest(rel, target.read_bytes())
            if current == new:
                manifest[rel] = new
                report["unchanged"].append(rel)
                continue
            if current != manifest.get(rel):  # edited (or not ours): the student's work
                report["kept"].append(rel)
                continue
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(text, encoding="utf-8")
        manifest[rel] = new
        report["written"].append(rel)
    manifest_path.write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n")
    return report


def build_student(out: Path = DEFAULT_OUT) -> dict[str, list[str]]:
    return install({**student_lessons(), **released_exercises()}, out)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="edition", required=True)
    student = sub.add_parser("student", help="write the student's course root (make lab)")
    student.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = ap.parse_args(argv)
    out = args.out.resolve()
    report = build_student(out)
    for rel in report["kept"]:
        print(f"editions: kept your edited {rel} (delete it to get the current version)")
    print(f"editions: student course in {out}: {len(report['written'])} written, "
          f"{len(report['unchanged'])} up to date, {len(report['kept'])} kept")
    return 0


if __name__ == "__main__":
    sys.exit(main())
