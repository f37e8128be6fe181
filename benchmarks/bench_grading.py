"""Grading throughput: 200 honest-but-varied de_casteljau submissions, isolation on.

    python benchmarks/bench_grading.py [--n 200] [--runs 3] [--workers N]

Each submission is the released notebook with every solution cell taken from a few honest
ways of writing it (loops or vectorized, lists or arrays, extra helper cells and prints,
sometimes a mistake), chosen with a seeded generator, so no two are alike and the marks vary.
A fresh temporary course is released once; each run grades all submissions with
``splinelab_course.grading`` autograde (in-process, as `make autograde` does), parallel workers
and the sandbox on. Reported: submissions per minute (median of the runs; the issue's baseline was
3.4 s per submission, 17.6 per minute), the peak memory of the whole process tree (sum of
the resident sizes of the grader and everything under it, sampled every 0.1 s), and the CPU
time per submission of all those processes together (what the wall-clock rate becomes when
the machine is shared is the load average's business; the CPU time is not).
"""

from __future__ import annotations

import argparse
import os
import random
import shutil
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

import nbformat

from splinelab_course.grading import autograde
from splinelab_course.grading import commands as grading
from splinelab_course.layout import EXERCISES, Course

ROOT = Path(__file__).resolve().parents[1]

A = "de_casteljau"
BASELINE_PER_MIN = 60 / 3.4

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
    # a mistake: the midpoint construction whatever t is
    "def point(points, t):\n    return levels(points, 0.5)[-1][0]",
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
    # a mistake: the right polygon runs backwards
    """def split(points, t):
    lv = levels(points, t)
    return np.array([x[0] for x in lv]), np.array([x[-1] for x in lv])""",
]
CHOICES = {"levels": LEVELS, "point": POINT, "evaluate": EVALUATE, "split": SPLIT}


def make_submissions(course: Path, n: int, seed: int = 0) -> None:
    rng = random.Random(seed)
    released = nbformat.read(Course(course).release(A), as_version=4)
    for i in range(n):
        nb = nbformat.from_dict(released)
        for cell in nb.cells:
            gid = cell.metadata.get("nbgrader", {}).get("grade_id")
            if gid in CHOICES:
                cell.source = f"# student {i}\n" + rng.choice(CHOICES[gid])
        if rng.random() < 0.3:  # a scratch cell of the student's own
            nb.cells.insert(3, nbformat.v4.new_code_cell(f"x = {i}\nprint(P.shape, x)"))
        target = course / "submitted" / f"s{i:03d}" / A / f"{A}.ipynb"
        target.parent.mkdir(parents=True, exist_ok=True)
        nbformat.write(nb, target)


def tree_rss(root_pid: int) -> int:
    """Resident bytes of root_pid and all its descendants."""
    parents, rss = {}, {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            parents[int(d)] = int(fields[1])
            rss[int(d)] = int(fields[21]) * os.sysconf("SC_PAGE_SIZE")
        except (OSError, IndexError, ValueError):
            continue
    total = 0
    for pid in rss:
        p = pid
        while p > 1 and p != root_pid:
            p = parents.get(p, 0)
        if p == root_pid:
            total += rss[pid]
    return total


def run_once(course: Path, workers: int, timeout: float) -> tuple[float, int, dict]:
    shutil.rmtree(course / "autograded", ignore_errors=True)
    peak, stop = [0], threading.Event()

    def sample():
        while not stop.is_set():
            peak[0] = max(peak[0], tree_rss(os.getpid()))
            time.sleep(0.1)

    t = threading.Thread(target=sample, daemon=True)
    t.start()
    start, cpu0 = time.perf_counter(), os.times()
    res = grading.autograde(course, timeout=timeout, workers=workers)
    elapsed, cpu1 = time.perf_counter() - start, os.times()
    cpu = sum(cpu1[:4]) - sum(cpu0[:4])  # this process and every process under it
    stop.set()
    t.join()
    return elapsed, peak[0], res, cpu


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--workers", type=int, default=None, help="default: autograde's")
    ap.add_argument("--timeout", type=float, default=20)
    args, _ = ap.parse_known_args(argv)  # (benchmarks/run.py passes its own arguments)
    args.workers = args.workers or autograde.default_workers(args.n)
    os.environ["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), os.environ["PATH"]])
    with tempfile.TemporaryDirectory(prefix="bench-grading-") as tmp:
        course = Path(tmp)
        for name in ("nbgrader_config.py", "src", "source"):
            src = EXERCISES / name
            (shutil.copytree if src.is_dir() else shutil.copy)(src, course / name)
        grading.release(course, [A])
        make_submissions(course, args.n)
        rates, peaks, cpus = [], [], []
        for run in range(args.runs):
            load = os.getloadavg()[0]
            elapsed, peak, res, cpu = run_once(course, args.workers, args.timeout)
            cpus.append(cpu / len(res))
            isolated = all(r.get("isolated") for r in res.values())
            scores = sorted({r["score"] for r in res.values()})
            flagged = sum(bool(r["flags"]) for r in res.values())
            rate = len(res) / elapsed * 60
            rates.append(rate)
            peaks.append(peak)
            print(f"run {run + 1}: {len(res)} submissions in {elapsed:.1f} s = {rate:.1f}/min, "
                  f"peak memory {peak / 2**20:.0f} MiB, isolated={isolated}, "
                  f"scores {scores}, flagged {flagged}; CPU {cpu / len(res):.2f} s per "
                  f"submission; load average {load:.1f} on {os.cpu_count()} cores", flush=True)
    med = statistics.median(rates)
    print(f"median: {med:.1f} submissions/minute ({60 / med:.2f} s each) with {args.workers} "
          f"workers; baseline {BASELINE_PER_MIN:.1f}/min (3.4 s each): "
          f"{med / BASELINE_PER_MIN:.1f}x; peak memory {statistics.median(peaks) / 2**20:.0f} MiB")
    cpu = statistics.median(cpus)
    print(f"CPU time {cpu:.2f} s per submission (all processes): on {os.cpu_count()} idle cores "
          f"that is at most {60 * (os.cpu_count() or 1) / cpu:.0f} submissions/minute")
    return 0


if __name__ == "__main__":
    main()
