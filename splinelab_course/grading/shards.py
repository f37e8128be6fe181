"""Grade a large course in shards (one per Kubernetes Job pod) and merge the results back.

    python -m splinelab_course shard --index K --count N --into DIR [--course COURSE]
    python -m splinelab_course autograde --course DIR          # in each shard, anywhere
    python -m splinelab_course merge DIR1 DIR2 ... [--course COURSE]

``shard`` copies the course's instructor side (``nbgrader_config.py``, ``src/``, ``source/``,
``release/`` and the gradebook, if there are) and the submissions of the students whose
``crc32(name) mod N == K`` into DIR: a course directory of its own that ``autograde`` grades
like any other. The split depends only on the names, so every pod of an Indexed Job computes
the same one and each student lands in exactly one shard.

``merge`` brings the shards' results into the course: it copies each shard's
``autograded/<student>/<assignment>/`` (graded notebook, ``grading.json`` with score, cells and
flags, the submission's other files) into the course, records the scores in the course's
gradebook (nbgrader's tools, ``generate_feedback`` among them, read them from there) and
rewrites the course's ``grades.csv`` with every result, the ones it had and the merged ones.
The same submission may appear in several shards (a pod that was retried) if its results agree;
two different results for one submission are refused, naming each, before anything is written.
"""

from __future__ import annotations

import json
import os
import shutil
import zlib
from pathlib import Path

from ..layout import Course
from . import gradebook
from .release import release

INSTRUCTOR_SIDE = ["nbgrader_config.py", "src", "source", "release", "gradebook.db"]


def shard_of(student: str, count: int) -> int:
    """The shard of a student: crc32 of the name mod count (stable across processes, unlike
    Python's salted hash())."""
    if count < 1:
        raise ValueError(f"count must be at least 1, got {count}")
    return zlib.crc32(os.fsencode(student)) % count  # (the name's bytes, UTF-8 or not)


def make_shard(course: Path, index: int, count: int, into: Path) -> list[tuple[str, str]]:
    """Write shard ``index`` of ``count`` of the course's submissions into ``into`` (a new
    directory); return its (student, assignment) submissions."""
    if not 0 <= index < count:
        raise ValueError(f"index must be in 0..{count - 1}, got {index}")
    into = Path(into)
    if into.exists() and any(into.iterdir()):
        raise ValueError(f"--into {into} is not empty")
    into.mkdir(parents=True, exist_ok=True)
    os.chmod(into, 0o700)  # (a copy of the instructor's side and of the shard's submissions)
    (into / "submitted").mkdir(mode=0o700)
    for name in INSTRUCTOR_SIDE:
        src = course / name
        if src.is_dir():
            shutil.copytree(src, into / name)
        elif src.exists():
            shutil.copy2(src, into / name)
    taken = []
    for student_dir in sorted((course / "submitted").glob("*")):
        if student_dir.is_dir() and shard_of(student_dir.name, count) == index:
            shutil.copytree(student_dir, into / "submitted" / student_dir.name)
            taken += [(student_dir.name, a.name) for a in sorted(student_dir.iterdir())
                      if a.is_dir()]
    Course(into).protect()
    return taken


def graded_results(course: Path) -> dict[tuple[str, str], dict]:
    """Every autograded/<student>/<assignment>/grading.json of a course directory."""
    out = {}
    for f in sorted(Path(course).glob("autograded/*/*/grading.json")):
        out[(f.parent.parent.name, f.parent.name)] = json.loads(f.read_text())
    return out


def _differences(a: dict, b: dict) -> str:
    keys = sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))
    return ", ".join(f"{k} {a.get(k)!r} vs {b.get(k)!r}" for k in keys)


def merge(course: Path, shards: list[Path]) -> dict[tuple[str, str], dict]:
    """Merge the shards' autograded results into the course (see the module docstring);
    return every result the course now has. Raises ValueError on conflicting duplicates."""
    course = Path(course)
    where: dict[tuple[str, str], tuple[str, dict]] = {
        key: (f"{course} (already merged)", r) for key, r in graded_results(course).items()}
    incoming: dict[tuple[str, str], Path] = {}
    conflicts = []
    for shard in map(Path, shards):
        if not (shard / "autograded").is_dir():
            raise ValueError(f"{shard} has no autograded/: grade it first "
                             f"(python -m splinelab_course autograde --course {shard})")
        for key, r in graded_results(shard).items():
            if key in where and where[key][1] != r:
                conflicts.append(f"{key[0]}/{key[1]}: {where[key][0]} and {shard} differ "
                                 f"({_differences(where[key][1], r)})")
                continue
            where.setdefault(key, (str(shard), r))
            incoming.setdefault(key, shard)
    if conflicts:
        raise ValueError("conflicting results for the same submission, nothing merged:\n  "
                         + "\n  ".join(conflicts))
    names = sorted({a for _, a in where})
    missing = [a for a in names if not Course(course).release(a).exists()]
    if missing or not (course / "gradebook.db").exists():
        release(course, missing or names)  # the gradebook needs the assignments
    for (student, a), shard in sorted(incoming.items()):
        dest = course / "autograded" / student / a
        if shard != course:
            shutil.copytree(shard / "autograded" / student / a, dest, dirs_exist_ok=True)
    results = {key: r for key, (_, r) in where.items()}
    gradebook.record(course, {k: results[k] for k in incoming})
    gradebook.write_csv(course, results)  # (which closes autograded/ and grades.csv again)
    return results
