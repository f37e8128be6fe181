"""Autograde a batch of submissions: plan, run each isolated, judge, score, flag, record.

1. Per assignment, the plan (:mod:`.judge` ``plan``) lists the questions every
   instructor cell asks of the solution names; it is computed once, in a clean process.
2. Per submission, the cells are matched to the released notebook by grade_id. Locked cells
   always run in the instructor's released version; a locked code cell whose source, type or
   nbgrader metadata differs from the released one is flagged "modified test cell" once (and
   replaced, as nbgrader would). The submission then runs in the sandbox
   (:mod:`.sandbox.jail`), several at a time, and answers the questions.
3. The judge (a separate clean process) runs the instructor's test cells on those answers.
4. A graded cell earns its points if the judge passed it and no tampering was detected in it
   or in the student cells since the previous graded cell. Scores go into nbgrader's
   gradebook (so nbgrader's own tools see them); autograded/<student>/<a>/ gets the notebook
   with its outputs and grading.json (scores, flags, the judge's messages).

Why not ``nbgrader autograde``: it runs the hidden tests in the student's kernel, where the
student's code can patch whatever the tests call, and it compares every test cell's checksum
against the gradebook's, which nbgrader computed on the source cell *with* its hidden tests,
before generate_assignment removed them (ComputeChecksums runs before ClearHiddenTests), so
every honest submission's test cell with hidden tests was reported as changed. Here a cell is
compared with the released cell, which is exactly what the student received.
"""

from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
import tempfile
import threading
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from queue import Queue

import nbformat
from nbgrader.utils import compute_checksum

from ..layout import PACKAGE_ROOT, Course
from ..processes import alive
from . import gradebook
from .cells import nbg
from .sandbox import channel, jail

OUTPUT_LIMIT = 1 << 20  # characters a submission may print in total
RETRY_ROUNDS = 1  # how often a question built from an earlier answer is asked again
JUDGE_BATCH = 25  # submissions per judge run at least (each run is a jail of its own)
JUDGE_TIMEOUT = 60  # seconds the judge may spend on one submission ("judge limit" beyond)
JUDGE_QUOTA = 512 << 20  # bytes of the judge's directory (the captures of its submissions)
CAPTURES_MAX = JUDGE_QUOTA // 2  # bytes of one judge run's captures (a submission's: < 30 MiB)
START_SLACK = 10  # seconds of a submission's time budget for starting up
MAX_NOTEBOOK = 20 << 20  # bytes of a submitted notebook



def _python_env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(PACKAGE_ROOT), env.get("PYTHONPATH", "")]).rstrip(
        os.pathsep)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    env.setdefault("MPLBACKEND", "Agg")
    return env


def judge_process(cmd: str, *paths: Path) -> None:
    """Run the judge (:mod:`.judge`) in a fresh Python process (raises on failure)."""
    proc = subprocess.run([sys.executable, "-m", "splinelab_course.grading.judge", cmd,
                           *map(str, paths)], env=_python_env(), capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"judge {cmd} failed:\n{proc.stdout}{proc.stderr}")


def plans_for(course: Path, names: list[str], work: Path) -> dict[str, dict]:
    """The plan of every assignment, computed in one clean process."""
    args = []
    for a in names:
        args += [course / "source" / a / f"{a}.ipynb", work / f"{a}.plan.json"]
    judge_process("plan", *args)
    return {a: json.loads((work / f"{a}.plan.json").read_text()) for a in names}


# ------------------------------------------------------------------------ steps
def integrity(cell, released_cell) -> str | None:
    """Why a locked cell of the submission is not the released one (None if it is)."""
    if cell.cell_type != released_cell.cell_type:
        return "modified test cell (cell type changed)"
    if cell.source != released_cell.source:
        return "modified test cell"
    meta = nbg(cell)
    try:
        if compute_checksum(cell) != compute_checksum(released_cell):
            return "modified test cell (metadata changed)"
    except Exception:  # noqa: BLE001 (forged metadata nbgrader cannot checksum: points "two")
        return "modified test cell (metadata changed)"
    if meta.get("points") != nbg(released_cell).get("points"):
        return "modified test cell (points changed)"
    return None


def steps_for(sub, released, plan: dict) -> tuple[list[dict], dict[str, list[str]]]:
    """The runner's steps in the instructor's cell order, and integrity flags by grade_id.

    Solution cells come from the submission (a missing one runs as the stub); locked cells
    from the released notebook; cells the student added run after the known cell they followed.
    """
    rel_cells = [c for c in released.cells if nbg(c).get("grade_id")]
    rel = {nbg(c)["grade_id"]: c for c in rel_cells}
    by_id, extras, anchor, flags = {}, {}, None, {}
    for cell in sub.cells:
        gid = nbg(cell).get("grade_id")
        if gid in rel and gid not in by_id:
            by_id[gid] = cell
            anchor = gid
        elif cell.cell_type == "code" and (gid is None or gid not in rel):
            extras.setdefault(anchor, []).append(cell)
    steps = []

    def student(cell, gid):
        steps.append({"kind": "student", "cell": gid, "source": cell.source})

    for c in extras.get(None, []):
        student(c, "start")
    for c in rel_cells:
        gid = nbg(c)["grade_id"]
        mine = by_id.get(gid)
        if nbg(c).get("solution"):
            if c.cell_type == "code":
                student(mine if mine is not None and mine.cell_type == "code" else c, gid)
        elif c.cell_type == "code":
            if mine is None:
                flags.setdefault(gid, []).append("deleted test cell")
            elif (why := integrity(mine, c)) is not None:
                flags.setdefault(gid, []).append(why)
            steps.append({"kind": "instructor", "cell": gid, "source": c.source,
                          "graded": bool(nbg(c).get("grade")),
                          "questions": [{k: q[k] for k in ("name", "kind", "args", "kwargs",
                                                          "trace_memory") if k in q}
                                        for q in plan["cells"].get(gid, [])]})
        for x in extras.get(gid, []):
            student(x, gid)
    return steps, flags


# ------------------------------------------------------------------------ one submission
def run_submission(job_dir: Path, files: dict[str, Path], steps: list[dict], plan: dict,
                   slot: int, timeout: float, budget: float, isolate: bool,
                   server: jail.JailServer):
    """Run the steps in the sandbox; if the runner had to be killed in a step (it ignored the
    timeout's interrupts), go on in a fresh runner: it replays the cells before that step for
    their definitions (skipping any that ran out of time) and answers the rest, so every cell
    after a runaway one is still judged. ``budget`` seconds bound all the runs together, and
    one :class:`.sandbox.channel.Allowance` what the grader keeps of them.
    Returns the run_job result of the whole."""
    job = {"modules": plan["modules"], "output_limit": OUTPUT_LIMIT, "paths": [str(PACKAGE_ROOT)],
           "timeout": timeout, "forbidden": plan.get("forbidden", [])}
    allowance = channel.Allowance()

    def run(job_steps, n, left):
        questions = [s.get("questions", []) if s["kind"] == "instructor" and not s.get("replay")
                     else [] for s in job_steps]
        sent = [{k: v for k, v in s.items() if k != "questions"} |
                ({"n_questions": len(q)} if s["kind"] == "instructor" else {})
                for s, q in zip(job_steps, questions)]
        return jail.run_job(dict(job, steps=sent), questions, files,
                                   job_dir.with_name(f"{job_dir.name}-{n}") if n else job_dir,
                                   slot, timeout, left, isolate, server, allowance)

    whole = run(steps, 0, budget)
    left = budget - whole["elapsed"]
    killed = []  # the steps a runner was killed in
    while whole["status"] == "killed after the cell timeout" and whole["killed_step"] is not None \
            and len(killed) < len(steps) and not whole["forged"]:
        k = whole["killed_step"]
        killed.append(k)
        events = whole["events"] + [
            {"event": "flag", "flag": "timeout", "trusted": True},  # (the current step)
            {"event": "end", "step": k, "stdout": "",
             "error": "CellTimeoutError: the cell ran out of time (the interrupt was ignored)"}]
        if not any(s["kind"] == "instructor" for s in steps[k + 1:]) or left <= 0:
            whole = dict(whole, events=events)  # (nothing left to ask, or no time)
            break
        timed_out = set(killed) | _timed_out_steps(whole["events"])
        resume = [{"kind": "skip", "cell": s["cell"]} if j in timed_out and j <= k
                  else dict(s, replay=True) if j < k else s for j, s in enumerate(steps)]
        nxt = run(resume, len(killed), left)
        left -= nxt["elapsed"]
        current = None
        for ev in nxt["events"]:  # the replayed steps said their piece in the earlier run
            if ev.get("event") == "begin":
                current = ev.get("step")
            if ev.get("event") == "done" or (isinstance(current, int) and current > k):
                events.append(ev)
        log = whole["stdout"] + f"\n--- resumed after the kill in cell {steps[k]['cell']}\n"
        whole = dict(nxt, events=events, stdout=(log + nxt["stdout"])[-8000:],
                     output_limit_hit=whole["output_limit_hit"] or nxt["output_limit_hit"])
    if killed and whole["status"] == "ok":
        cells = ", ".join(steps[k]["cell"] for k in killed)
        whole["status"] = f"ok (resumed after a kill at the cell timeout in {cells})"
    return whole


def _timed_out_steps(events) -> set[int]:
    out, current = set(), None
    for ev in events:
        if ev.get("event") == "begin":
            current = ev.get("step")
        elif ev.get("event") == "flag" and ev.get("flag") == "timeout":
            out.add(current)
    return out


def collect(steps: list[dict], run: dict, integrity_flags: dict) -> tuple[dict, dict, dict]:
    """From the run's checked messages (:mod:`.sandbox.channel`): answers by cell (one JSON
    text per question, "missing" for those never answered), flags by graded cell, outputs by
    cell."""
    answers, outputs, step_flags = {}, {}, {}
    current, ended = None, set()
    for ev in run["events"]:
        kind = ev.get("event")
        if kind == "begin":
            current = ev["step"]
            if steps[current]["kind"] == "instructor":
                answers[steps[current]["cell"]] = []
        elif kind == "flag":
            step_flags.setdefault(current if current is not None else 0, []).append(ev["flag"])
        elif kind == "answer" and current is not None:
            answers[steps[current]["cell"]].append(ev["answer"])
        elif kind == "end" and current is not None:
            ended.add(current)
            outputs[steps[current]["cell"]] = {"stdout": ev.get("stdout", ""),
                                               "error": ev.get("error")}
    for step in steps:
        got = answers.get(step["cell"])
        if step["kind"] == "instructor" and got is not None:
            got += [json.dumps({"missing": "it was not asked (the cell ended before)"})] * (
                len(step.get("questions", [])) - len(got))
    graded = [i for i, s in enumerate(steps) if s["kind"] == "instructor" and s["graded"]]
    if current is not None and current not in ended:  # the process died inside a step
        why = "timeout" if "timeout" in run["status"] else "early exit (the process ended)"
        if "time budget" not in run["status"]:
            step_flags.setdefault(current, []).append(why)
    if run.get("output_limit_hit"):
        step_flags.setdefault(current if current is not None else 0, []).append("huge output")
    flags: dict[str, list[str]] = {}
    pending: list[str] = []
    for i, step in enumerate(steps):
        pending += step_flags.get(i, [])
        if step["kind"] == "instructor":
            pending += integrity_flags.get(step["cell"], [])
        if i in graded:
            if pending:
                flags[step["cell"]] = list(dict.fromkeys(pending))
            pending = []
    if pending and graded:  # after the last graded cell: it is the one that was cheated
        last = steps[graded[-1]]["cell"]
        flags[last] = list(dict.fromkeys(flags.get(last, []) + pending))
    return answers, flags, outputs


# ------------------------------------------------------------------------ batch
def grade_all(course: Path, subs: list[tuple[str, str]], timeout: float,
              workers: int | None = None, isolate: bool | None = None,
              judge_timeout: float = JUDGE_TIMEOUT) -> dict:
    """Plan every assignment, run every submission (``workers`` at a time, any assignment),
    then judge each assignment's answers in a sandbox of their own, also in parallel. The
    sandbox shows only an allow-list (:func:`.sandbox.jail.build_root`): the course, the
    checkout's exercises/ and any other folder are never in it."""
    if isolate is None or isolate:  # fail closed: no sandbox, no grading, unless asked for
        if (why := jail.isolation_missing()) is not None:
            raise IsolationUnavailable(
                f"the sandbox cannot run here ({why}); grading untrusted submissions without it "
                "lets them read and write anything the grader can: run as root on Linux, or "
                "pass --no-isolation to grade without it")
        isolate = True
    workers = workers or default_workers(len(subs))
    Course(course).protect()
    base = _grading_dir()
    names = sorted({a for _, a in subs})
    slots: Queue = Queue()
    for i in range(workers):
        slots.put(i)
    servers = _Servers()
    try:
        plans = plans_for(course, names, base)
        books = {a: _Assignment(course, a, plans[a]) for a in names}
        servers.preload = sorted({"numpy", "numpy.linalg", "numpy.testing", "ctypes"} | {
            m for p in plans.values() for m in p["modules"] if m in ("numpy", "sympy", "math")}
            | {name.rpartition(".")[0] for p in plans.values() for name in p["forbidden"]})

        def one(job):
            i, (student, a) = job
            return (student, a), _run_one(course, books[a], student, base / f"s{i}", slots,
                                          timeout, isolate, servers)

        with ThreadPoolExecutor(workers) as pool:
            ran = dict(pool.map(one, enumerate(subs)))
        chunks = []  # (assignment, part, students): big batches judged in several processes
        for a in names:
            students = [s for s, b in ran if b == a]
            n = max(1, min(workers, len(students) // JUDGE_BATCH))
            chunks += [(a, k, students[k::n]) for k in range(n)]
        with ThreadPoolExecutor(workers) as pool:  # the judging, split over the workers too
            parts = list(pool.map(lambda c: _judge(books[c[0]], {
                s: ran[(s, c[0])] for s in c[2]}, base, c[1], slots, servers, isolate,
                judge_timeout), chunks))
        verdicts = {a: {} for a in names}
        for (a, _, _), part in zip(chunks, parts):
            verdicts[a].update(part)
        for round_no in range(RETRY_ROUNDS):  # questions that depend on an earlier (wrong) answer
            again = {(s, a): {g: v["retry"] for g, v in verdicts[a].get(s, {}).items()
                              if "retry" in v} for s, a in ran}
            again = {k: v for k, v in again.items() if v}
            if not again:
                break

            # (work folders are numbered: a student's folder name may be as long as a name
            # can be, and a path holding it twice could not be made)
            def rerun(job, round_no=round_no):
                k, ((student, a), cells) = job
                own = dict(ran[(student, a)].get("plan_cells", {}), **cells)
                plan = dict(books[a].plan, cells=dict(books[a].plan["cells"], **own))
                r = _run_one(course, books[a], student, base / f"r{round_no}-{k}",
                             slots, timeout, isolate, servers, plan)
                r["plan_cells"] = own
                return (student, a), r

            with ThreadPoolExecutor(workers) as pool:
                redone = dict(pool.map(rerun, enumerate(again.items())))
            for k, ((student, a), r) in enumerate(redone.items()):
                ran[(student, a)] = r
                verdicts[a].update(_judge(books[a], {student: r}, base, f"r{round_no}-{k}",
                                          slots, servers, isolate, judge_timeout))
    finally:
        servers.close()
        if not os.environ.get("SPLINELAB_KEEP_GRADING"):
            shutil.rmtree(base, ignore_errors=True)
    results = {}
    for (student, a), r in ran.items():
        try:
            row = _score(books[a], r, verdicts[a].get(student, {}))
        except Exception as exc:  # noqa: BLE001 (that submission 0, the others go on)
            r = {"status": "error", "error": f"could not be scored: {exc}"[:500]}
            row = _score(books[a], r, {})
        row["isolated"] = isolate
        row["isolation"] = "sandbox" if isolate else "none (--no-isolation)"
        try:
            _write_graded(course, student, a, row, r, books[a].released)
        except Exception as exc:  # noqa: BLE001
            row = dict(_score(books[a], {"status": "error", "error": f"could not be written: "
                                         f"{exc}"[:500]}, {}), isolated=row["isolated"],
                       isolation=row["isolation"])
            _write_graded(course, student, a, row, {}, books[a].released)
        results[(student, a)] = row
    gradebook.record(course, results)
    return results


class IsolationUnavailable(RuntimeError):
    """The sandbox cannot run on this machine and --no-isolation was not given."""


GRADING_DIR = "splinelab-grading-"  # (+ mkdtemp's suffix, in TMPDIR)
GRADER_PID = "grader.pid"


def _grading_dir() -> Path:
    """A new grading directory, the grader's alone (mkdtemp's 0700: it holds the plans, the
    hidden tests, every student's notebook and answers; each jail sees copies, in a tmpfs of
    its own), with a note of the grader's pid. First, the ones that graders which have ended
    left behind (killed mid-run) are removed: this user's own, with such a note."""
    for d in Path(tempfile.gettempdir()).glob(GRADING_DIR + "*"):
        try:
            st = d.lstat()
            if st.st_uid != os.geteuid() or not stat.S_ISDIR(st.st_mode):
                continue
            pid = int((d / GRADER_PID).read_text())
        except (OSError, ValueError):
            continue
        if pid != os.getpid() and not alive(pid):
            shutil.rmtree(d, ignore_errors=True)
    base = Path(tempfile.mkdtemp(prefix=GRADING_DIR))
    (base / GRADER_PID).write_text(str(os.getpid()))
    return base


def default_workers(n_submissions: int) -> int:
    """Two sandboxes per core: a submission's run waits (on its jail's set-up, the pipe, the
    grader) about as long as it computes, so one per core leaves the cores idle half the time."""
    return max(1, min(n_submissions, 2 * (os.cpu_count() or 1)))


class _Assignment:
    def __init__(self, course: Path, name: str, plan: dict):
        self.name, self.plan = name, plan
        self.source_path = course / "source" / name / f"{name}.ipynb"
        self.released_path = course / "release" / name / f"{name}.ipynb"
        self.released = nbformat.read(self.released_path, as_version=4)
        self.points = {nbg(c)["grade_id"]: float(nbg(c)["points"]) for c in self.released.cells
                       if nbg(c).get("grade")}
        self.code_cells = sum(c.cell_type == "code" for c in self.released.cells)


class _Servers:
    """One jail server per worker slot, started on the slot's first submission."""

    def __init__(self):
        self.preload, self.by_slot, self.lock = [], {}, threading.Lock()

    def get(self, slot: int) -> jail.JailServer:
        with self.lock:
            if slot not in self.by_slot:
                self.by_slot[slot] = jail.JailServer(self.preload, [str(PACKAGE_ROOT)])
            return self.by_slot[slot]

    def close(self):
        for server in self.by_slot.values():
            server.close()


def _run_one(course, book, student, job_dir, slots, timeout, isolate, servers,
             plan=None) -> dict:
    folder = course / "submitted" / student / book.name
    sub_path = folder / f"{book.name}.ipynb"
    try:
        if folder.is_symlink() or folder.parent.is_symlink():
            raise ValueError("the submission's folder is a symbolic link")
        text = read_regular(sub_path, MAX_NOTEBOOK)
        sub = nbformat.reads(text, as_version=4)
    except Exception as exc:  # noqa: BLE001 (not a notebook: graded 0, batch goes on)
        return {"status": "error", "error": f"not a readable notebook: {exc}"}
    try:
        check_cells(sub)
        odd = [printable(p.name) for p in folder.iterdir()
               if p != sub_path and not _is_regular(p)]
        plan = plan or book.plan
        steps, iflags = steps_for(sub, book.released, plan)
    except Exception as exc:  # noqa: BLE001 (a notebook no grader can follow: 0, batch goes on)
        return {"status": "error", "error": f"not a gradable notebook: {exc}"[:500]}
    if odd:  # (on the first graded cell: the submission as a whole)
        first = next((s["cell"] for s in steps if s["kind"] == "instructor" and s["graded"]),
                     None)
        iflags.setdefault(first, []).append(
            f"not a regular file in the submission ({', '.join(sorted(odd))[:200]})")
    files = {sub_path.name: job_dir.parent / f"{job_dir.name}.ipynb"}
    files[sub_path.name].write_text(text)
    for extra in book.released_path.parent.iterdir():  # the assignment's data files
        if extra.is_file() and extra.suffix != ".ipynb":
            files[extra.name] = extra
    added = sum(s["kind"] == "student" for s in steps) - sum(
        bool(nbg(c).get("solution")) and c.cell_type == "code" for c in book.released.cells)
    budget = timeout * book.code_cells + START_SLACK  # (added cells do not add time)
    slot = slots.get()
    try:
        run = run_submission(job_dir, files, steps, plan, slot, timeout, budget, isolate,
                             servers.get(slot))
    finally:
        slots.put(slot)
    answers, flags, outputs = collect(steps, run, iflags)
    # (on disk until the judge reads them: the grader holds no submission's answers for long)
    kept = job_dir.with_name(f"{job_dir.name}.answers.json")
    kept.write_text("{%s}" % ",".join(f"{json.dumps(gid)}:[{','.join(texts)}]"
                                      for gid, texts in answers.items()))
    out = {"status": run["status"], "answers": kept, "flags": flags, "outputs": outputs,
           "sub": sub, "steps": steps}
    if added > 0:
        out["notes"] = [f"{added} added code cell(s): they run within the same time budget"]
    if run["status"] != "ok":  # what the sandbox printed last (a killed runner's stack dump)
        out["log"] = run["stdout"]
    return out


CELL_TYPES = ("code", "markdown", "raw")


def check_cells(nb) -> None:
    """ValueError unless every cell is a mapping with a known ``cell_type``, a text
    ``source`` and, where it has nbgrader metadata, a mapping whose ``grade_id`` is text and
    whose ``points`` is a number (what the grader reads of a cell; nbformat only logs a
    notebook that breaks its schema)."""
    cells = nb.get("cells")
    if not isinstance(cells, list):
        raise ValueError("its cells are not a list")
    for i, cell in enumerate(cells):
        if not isinstance(cell, dict) or cell.get("cell_type") not in CELL_TYPES:
            raise ValueError(f"cell {i} has no cell_type of {CELL_TYPES}")
        if not isinstance(cell.get("source"), str):
            raise ValueError(f"cell {i} has no text source")
        meta = cell.get("metadata", {})
        if not isinstance(meta, dict):
            raise ValueError(f"cell {i}'s metadata is not a mapping")
        if "nbgrader" not in meta:
            continue
        grader = meta["nbgrader"]
        if not isinstance(grader, dict):
            raise ValueError(f"cell {i}'s nbgrader metadata is not a mapping")
        if not isinstance(grader.get("grade_id", ""), str):
            raise ValueError(f"cell {i}'s grade_id is not text")
        points = grader.get("points", 0)
        if isinstance(points, bool) or not isinstance(points, (int, float)):
            raise ValueError(f"cell {i}'s points are not a number")


def printable(name: str) -> str:
    """A file name as text: bytes that are not UTF-8 written as \\xNN escapes."""
    return os.fsencode(name).decode("utf-8", "backslashreplace")


def _is_regular(p: Path) -> bool:
    """A regular file with one name: no symbolic link, device, directory or hard link."""
    st = os.lstat(p)
    return stat.S_ISREG(st.st_mode) and st.st_nlink == 1


def read_regular(path: Path, limit: int) -> str:
    """The text of ``path`` if it is a regular file (opened without following a link) of at
    most ``limit`` bytes, else ValueError."""
    fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode) or st.st_nlink != 1:
            raise ValueError("not a regular file")
        if st.st_size > limit:
            raise ValueError(f"larger than {limit >> 20} MiB")
        with os.fdopen(fd, "rb", closefd=False) as f:
            return f.read(limit + 1).decode()
    finally:
        os.close(fd)


def _judge(book, ran: dict, base: Path, part, slots, servers, isolate,
           judge_timeout: float = JUDGE_TIMEOUT) -> dict:
    """The judge's verdicts on ``ran``'s answers, in sandboxes of their own (jails with the
    role "judge": the grading user, no network, the limits), as many submissions per judge
    run as fit CAPTURES_MAX. A run that ends before it judged all of them (it died, or took
    longer than ``judge_timeout`` seconds on one) is charged to none of them: the first it did
    not judge is judged again alone, the rest together after it. A submission the judge
    cannot finish alone is failed with the flag "judge limit"."""
    visible = {nbg(c)["grade_id"]: c.source for c in book.released.cells if nbg(c).get("grade")}
    queue = [[s for s, r in ran.items() if "answers" in r]]
    verdicts: dict = {}
    attempt = 0
    while queue:
        group = queue.pop(0)
        folder = base / f"j-{book.name}-{part}-{attempt}"
        attempt += 1
        grader = folder / ".grader"
        grader.mkdir(parents=True)
        shutil.copyfile(book.source_path, grader / "source.ipynb")
        shutil.copyfile(base / f"{book.name}.plan.json", grader / "plan.json")
        sent = _write_captures(grader / "captures.json", {"visible": visible}, group, ran)
        slot = slots.get()
        try:
            got = jail.run_judge(folder, slot, judge_timeout, isolate, servers.get(slot),
                                 JUDGE_QUOTA)
        finally:
            slots.put(slot)
        verdicts.update((s, got[s]) for s in sent if s in got)
        left = [s for s in sent if s not in got]
        if left and len(sent) == 1:
            verdicts[left[0]] = {gid: {"passed": False, "judge_limit": True,
                                       "message": "the judge ran out of time or memory on "
                                       "these answers"} for gid in book.points}
        elif left:
            queue += [[left[0]], left[1:]]
        queue += [group[len(sent):]]
        queue = [g for g in queue if g]
    return verdicts


def _write_captures(path: Path, shared: dict, students: list[str], ran: dict) -> list[str]:
    """Write the captures of the first of ``students`` that fit in CAPTURES_MAX bytes (at
    least one) in :func:`.judge.read_captures`' format; return those students."""
    sent, size = [], 0
    with open(path, "w") as f:
        size += f.write(json.dumps(shared) + "\n")
        for s in students:
            plan_cells = json.dumps(ran[s].get("plan_cells", {}))
            head = f'[{json.dumps(s)}, {{"plan_cells": {plan_cells}, "answers": '
            n = len(head) + ran[s]["answers"].stat().st_size + 3
            if sent and size + n > CAPTURES_MAX:
                break
            f.write(head)
            with open(ran[s]["answers"]) as answers:
                shutil.copyfileobj(answers, f)
            f.write("}]\n")
            size += n
            sent.append(s)
    return sent


def _score(book, r: dict, verdict: dict) -> dict:
    flags = r.get("flags", {})
    limit = [gid for gid, v in verdict.items() if v.get("judge_limit")]
    if limit:  # (the judge gave up on this submission: every cell 0, the first one flagged)
        flags = dict(flags, **{limit[0]: flags.get(limit[0], []) + ["judge limit"]})
    cells = {gid: (p if verdict.get(gid, {}).get("passed") and not flags.get(gid) else 0.0)
             for gid, p in book.points.items()}
    messages = {gid: verdict[gid]["message"] for gid in book.points
                if gid in verdict and not verdict[gid]["passed"]}
    if r["status"] == "error":
        messages = {gid: r.get("error", "") for gid in book.points}
    row = {"score": sum(cells.values()), "max_score": sum(book.points.values()),
           "status": r["status"], "cells": cells, "flags": flags, "messages": messages}
    if r["status"] == "error":
        row["error"] = r.get("error", "")
    if r.get("notes"):
        row["notes"] = r["notes"]
    if r.get("log"):
        row["log"] = r["log"]
    return row


def _write_graded(course, student, assignment, row, ran, released):
    folder = course / "autograded" / student / assignment
    folder.mkdir(parents=True, exist_ok=True)
    # nbgrader's generate_feedback / release_feedback (the exchange's feedback path) expect
    # these two files of the submission beside the graded notebook, as nbgrader autograde
    # leaves them; nothing else of the student's is copied (a grading.json of theirs would
    # stand in for the grader's)
    for name in NBGRADER_FILES:
        extra = course / "submitted" / student / assignment / name
        if extra.exists() and _is_regular(extra):  # (never a link to elsewhere)
            shutil.copyfile(extra, folder / name, follow_symlinks=False)
    (folder / "grading.json").write_text(json.dumps(row, indent=1))
    if "sub" not in ran:
        return
    nb = nbformat.v4.new_notebook(metadata=released.metadata)
    # per known cell: the source that ran for it (a solution: the student's first cell of that
    # id), then the cells the student added after it, each as a cell of its own
    sources: dict = {}
    added: dict = {}
    solutions = released_solutions(released)
    for s in ran["steps"]:
        if s["kind"] != "student":
            continue
        if s["cell"] in sources or s["cell"] not in solutions:
            added.setdefault(s["cell"], []).append(s["source"])
        else:
            sources[s["cell"]] = s["source"]
    nb.cells += [added_cell(src) for src in added.get("start", [])]
    for c in released.cells:
        cell = nbformat.from_dict(json.loads(json.dumps(c)))
        gid = nbg(c).get("grade_id")
        if nbg(c).get("solution") and gid in sources:
            cell.source = sources[gid]
        if cell.cell_type == "code":
            o = ran["outputs"].get(gid, {})
            cell.outputs = []
            if o.get("stdout"):
                cell.outputs.append(nbformat.v4.new_output("stream", name="stdout",
                                                           text=o["stdout"]))
            if o.get("error"):
                head = o["error"].split(":")[0].strip().splitlines()
                ename = (head[-1][:60] if head else "") or "Error"
                if "timeout" in o["error"] or "CellTimeoutError" in o["error"]:
                    ename = "CellTimeoutError"
                cell.outputs.append(nbformat.v4.new_output(
                    "error", ename=ename, evalue="", traceback=o["error"].splitlines()))
        nb.cells.append(cell)
        nb.cells += [added_cell(src) for src in added.get(gid, [])] if gid else []
    (folder / f"{assignment}.ipynb").write_text(json.dumps(nb, indent=1))  # (no re-validation)


NBGRADER_FILES = ("timestamp.txt", "submission_secret.txt")


def released_solutions(released) -> set[str]:
    """The grade ids of the released notebook's solution code cells."""
    return {nbg(c)["grade_id"] for c in released.cells
            if nbg(c).get("solution") and c.cell_type == "code" and nbg(c).get("grade_id")}


def added_cell(source: str):
    """A code cell the student added, as the graded notebook shows it (marked, no outputs)."""
    return nbformat.v4.new_code_cell(source, metadata={"splinelab": {"added": True}})
