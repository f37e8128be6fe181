"""The student and the instructor edition of the course, from one source.

    python scripts/editions.py student [--out build/course]

writes the student's course root, the folder ``make lab`` serves::

    build/course/NN_topic.ipynb                       every lesson, student edition
    build/course/exercises/<a>/<a>.ipynb              every exercise, as released to students

The student edition of a lesson (``notebooks.student_edition``) has no speaker notes, no cell
tagged ``instructor`` and the code of its ``check`` cells collapsed; the exercises are
nbgrader's released versions (solutions replaced by stubs, hidden tests removed), made with
nbgrader's own ``generate_assignment`` preprocessors in this one process (``make release``
runs the same steps per assignment through the gradebook and writes identical notebooks).
Nothing from ``lessons/src``, ``exercises/source`` or ``exercises/src`` is copied.

A rebuild never overwrites a student's work: ``.edition.json`` in the root records the
hash of every file as written; a file is (re)written only if it is missing or still exactly
as last written (untouched), and an edited file is kept and reported.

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

sys.path.insert(0, str(Path(__file__).resolve().parent))
import notebooks  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
LESSONS = ROOT / "lessons"
EXERCISES = ROOT / "exercises"
DEFAULT_OUT = ROOT / "build" / "course"
MANIFEST = ".edition.json"


def lesson_sources() -> list[Path]:
    return sorted((LESSONS / "src").glob("[0-9][0-9]_*.py"))


def assignment_names(course: Path = EXERCISES) -> list[str]:
    return sorted(p.stem for p in (course / "src").glob("*.py"))


def student_lessons() -> dict[str, str]:
    """{relative path in the course root: notebook text} for every lesson."""
    return {f"{src.stem}.ipynb": notebooks.render(notebooks.student_edition(
        notebooks.read_source(src))) for src in lesson_sources()}


def _release_config(course: Path):
    """nbgrader's configuration of the course (stubs for solutions, ...)."""
    from traitlets.config import Config, PyFileConfigLoader

    config = Config()
    if (course / "nbgrader_config.py").exists():
        config.merge(PyFileConfigLoader("nbgrader_config.py", path=str(course)).load_config())
    return config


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
    config = _release_config(course)
    out = {}
    for a in assignment_names(course):
        source = nbformat.read(course / "source" / a / f"{a}.ipynb", as_version=4)
        out[f"exercises/{a}/{a}.ipynb"] = notebooks.render(release_notebook(source, config))
    return out


def _digest(text: str | bytes) -> str:
    data = text.encode("utf-8") if isinstance(text, str) else text
    return hashlib.sha256(data).hexdigest()


def install(files: dict[str, str], out: Path) -> dict[str, list[str]]:
    """Write files into out, keeping every file a student has changed since it was written.

    Returns {"written": [...], "kept": [...], "unchanged": [...]} (relative paths)."""
    out.mkdir(parents=True, exist_ok=True)
    manifest_path = out / MANIFEST
    manifest = json.loads(manifest_path.read_text()) if manifest_path.exists() else {}
    report: dict[str, list[str]] = {"written": [], "kept": [], "unchanged": []}
    for rel, text in sorted(files.items()):
        target = out / rel
        new = _digest(text)
        if target.exists():
            current = _digest(target.read_bytes())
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
