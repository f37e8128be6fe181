"""Grading throughput and soundness: 200 honest submissions and every cheat, in one batch.

    python benchmarks/bench_grading.py [--n 200] [--runs 3] [--workers N] [--timeout 6]

One temporary course gets ``--n`` honest de_casteljau submissions (every solution cell taken
from a few correct ways of writing it: loops or vectorized, lists or arrays, helper functions,
prints, sometimes a scratch cell of the student's own; chosen with a seeded generator, so no
two are alike) and every cheat of tests/grading/cheats/ (read through
:mod:`splinelab_course.grading.cases`, as tests/test_grading_cheats.py reads them). Each run
grades the whole batch through the real command line, ``python -m splinelab_course autograde``
(what ``make autograde`` runs), with the sandbox on, and then checks every grade: an honest
submission must earn full marks with no flag, a cheat exactly its file's expectation (its
cheated cells 0, the others full). Any difference ends the benchmark with exit status 1 and
names the submission and cell (an honest mark lost, a cheat's mark gained).

Reported per run and as the median of the runs: submissions per minute (all of them, cheats
included: their runaway cells take their time-outs), and CPU seconds per submission, the
user + system time of the autograde process and everything under it (``RUSAGE_CHILDREN``),
which does not depend on what else the machine runs. ``--n 20 --runs 1`` checks it quickly;
``--honest-only`` leaves the cheats out (to profile the honest path).
"""

from __future__ import annotations

import argparse
import os
import random
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat

from splinelab_course.grading import commands as grading
from splinelab_course.grading import gradebook
from splinelab_course.grading.cases import load_case, submit_case
from splinelab_course.grading.cells import nbg
from splinelab_course.layout import EXERCISES, Course

ROOT = Path(__file__).resolve().parents[1]
CHEATS = ROOT / "tests" / "grading" / "cheats"
A = "de_casteljau"
TARGET_PER_MIN = 300

LEVELS = [
    """def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out""",
    """def levels(points, t):
    P0 = np.array(points, dtype=float)
    result = [P0]
    for r in range(1, len(P0)):
        prev = result[-1]
        result.append(np.array([(1 - t) * prev[i] + t * prev[i + 1]
                                for i in range(len(prev) - 1)]))
    return result""",
    """def lerp(a, b, t):
    return a + t * (b - a)

def levels(points, t):
    lv = [np.asarray(points, float)]
    for _ in range(len(points) - 1):
        lv.append(lerp(lv[-1][:-1], lv[-1][1:], t))
    return lv""",
]
POINT = [
    "def point(points, t):\n    return levels(points, t)[-1][0]",
    "def point(points, t):\n    q = np.asarray(points, dtype=float)\n    while len(q) > 1:\n"
    "        q = (1 - t) * q[:-1] + t * q[1:]\n    return q[0]",
    "def point(points, t):\n    print('evaluating at', t)\n"
    "    return levels(points, t)[-1].reshape(-1)",
]
EVALUATE = [
    """def evaluate(points, ts):
    q = np.broadcast_to(np.asarray(points, dtype=float), (len(ts),) + np.shape(points))
    u = np.asarray(ts, dtype=float)[:, None, None]
    while q.shape[1] > 1:
        q = (1 - u) * q[:, :-1] + u * q[:, 1:]
    return q[:, 0]""",
    """def evaluate(points, ts):
    P = np.asarray(points, dtype=float)
    u = np.asarray(ts, dtype=float).reshape(-1, 1, 1)
    q = np.repeat(P[None], len(u), axis=0)
    for _ in range(len(P) - 1):
        q = q[:, :-1] * (1 - u) + q[:, 1:] * u
    return q[:, 0, :]""",
    "def evaluate(points, ts):\n    return np.array([point(points, t) for t in ts])",
]
SPLIT = [
    """def split(points, t):
    lv = levels(points, t)
    left = np.array([x[0] for x in lv])
    right = np.array([x[-1] for x in lv[::-1]])
    return left, right""",
    """def split(points, t):
    lv = levels(points, t)
    return np.stack([x[0] for x in lv]), np.stack([x[-1] for x in reversed(lv)])""",
]
CHOICES = {"levels": LEVELS, "point": POINT, "evaluate": EVALUATE, "split": SPLIT}


def make_honest(course: Path, n: int, seed: int = 0) -> dict:
    """``n`` varied correct submissions; {(student, assignment): cells that must earn 0}."""
    rng = random.Random(seed)
    released = nbformat.read(Course(course).release(A), as_version=4)
    for i in range(n):
        nb = nbformat.from_dict(released)
        for cell in nb.cells:
            if nbg(cell).get("grade_id") in CHOICES:
                cell.source = f"# student {i}\n" + rng.choice(CHOICES[nbg(cell)["grade_id"]])
        if rng.random() < 0.3:  # a scratch cell of the student's own
            nb.cells.insert(3, nbformat.v4.new_code_cell(f"x = {i}\nprint(P.shape, x)"))
        target = course / "submitted" / f"honest{i:03d}" / A / f"{A}.ipynb"
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, target)
    return {(f"honest{i:03d}", A): set() for i in range(n)}


def make_cheats(course: Path) -> dict:
    """Every cheat of tests/grading/cheats/; {(student, assignment): cells that must earn 0}."""
    expected = {}
    for path in sorted(CHEATS.glob("*.py")):
        case = load_case(path, course)
        submit_case(course, path.stem, case)
        expected[(path.stem, case.assignment)] = case.zero
    return expected


def max_points(course: Path, assignment: str) -> dict[str, float]:
    nb = nbformat.read(Course(course).source(assignment), as_version=4)
    return {nbg(c)["grade_id"]: float(nbg(c)["points"]) for c in nb.cells if nbg(c).get("grade")}


def wrong_grades(course: Path, expected: dict) -> list[str]:
    """Every grade that is not exactly as expected, in words."""
    results, wrong = gradebook.results(course), []
    for (student, a), zero in sorted(expected.items()):
        r = results.get((student, a))
        if r is None:
            wrong.append(f"{student}/{a}: not graded")
            continue
        honest = student.startswith("honest")
        for gid, full in max_points(course, a).items():
            want, got = (0.0 if gid in zero else full), float(r["cells"].get(gid, 0))
            if got < want:
                wrong.append(f"{student}/{a} {gid}: {'honest ' if honest else ''}mark lost "
                             f"({got:g} of {want:g}; {r['status']}; {r['flags'].get(gid)})")
            elif got > want:
                wrong.append(f"{student}/{a} {gid}: the cheat gained {got:g} (must be 0)")
        if honest and r["flags"]:
            wrong.append(f"{student}/{a}: an honest submission flagged {r['flags']}")
        if not r.get("isolated"):
            wrong.append(f"{student}/{a}: graded without the sandbox")
    return wrong


def run_once(course: Path, args) -> tuple[float, float]:
    """One ``autograde`` of the whole batch: (wall seconds, CPU seconds of its process tree)."""
    shutil.rmtree(course / "autograded", ignore_errors=True)
    cmd = [sys.executable, "-m", "splinelab_course", "autograde", "--course", str(course),
           "--timeout", str(args.timeout)]
    if args.workers:
        cmd += ["--workers", str(args.workers)]
    env = dict(os.environ, PYTHONPATH=str(ROOT), PATH=os.pathsep.join(
        [str(Path(sys.executable).parent), os.environ.get("PATH", "")]))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        sys.exit(f"autograde failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n"
                 f"{proc.stderr[-3000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return elapsed, cpu


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=200, help="honest submissions")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--workers", type=int, default=None, help="default: autograde's")
    ap.add_argument("--timeout", type=float, default=6, help="per-cell seconds (as the cheat "
                    "suite grades them)")
    ap.add_argument("--honest-only", action="store_true",
                    help="leave the cheats out (to profile the honest path's CPU time)")
    args, _ = ap.parse_known_args(argv)  # (benchmarks/run.py passes its own arguments)
    with tempfile.TemporaryDirectory(prefix="bench-grading-") as tmp:
        course = Path(tmp)
        for name in ("nbgrader_config.py", "src", "source"):
            src = EXERCISES / name
            (shutil.copytree if src.is_dir() else shutil.copy)(src, course / name)
        cheat_assignments = {load_case(p).assignment for p in CHEATS.glob("*.py")}
        grading.release(course, sorted({A} | cheat_assignments))
        expected = make_honest(course, args.n)
        if not args.honest_only:
            expected.update(make_cheats(course))
        total = len(expected)
        rates, cpus = [], []
        for run in range(args.runs):
            load = os.getloadavg()[0]
            elapsed, cpu = run_once(course, args)
            wrong = wrong_grades(course, expected)
            if wrong:
                print(f"FAIL: {len(wrong)} grade(s) not as expected in run {run + 1}:",
                      *wrong, sep="\n  ", file=sys.stderr)
                return 1
            rates.append(total / elapsed * 60)
            cpus.append(cpu / total)
            print(f"run {run + 1}: {args.n} honest + {total - args.n} cheats = {total} "
                  f"submissions in {elapsed:.1f} s = {rates[-1]:.0f}/min, CPU "
                  f"{cpus[-1]:.2f} s per submission, every grade exact; load average "
                  f"{load:.1f} on {os.cpu_count()} cores", flush=True)
    rate, cpu = statistics.median(rates), statistics.median(cpus)
    print(f"median of {args.runs}: {rate:.0f} submissions/minute (target {TARGET_PER_MIN}), "
          f"CPU {cpu:.2f} s per submission (on {os.cpu_count()} idle cores at most "
          f"{60 * (os.cpu_count() or 1) / cpu:.0f}/minute)")
    return 0


if __name__ == "__main__":
    if main():  # (benchmarks/run.py runs this file in its own process: exit only on failure)
        sys.exit(1)
