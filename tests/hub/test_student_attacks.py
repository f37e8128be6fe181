"""A hostile student (and a curious instructor) on the running hub: each attack below worked on
an earlier hub and must now fail, and each has its positive control, the rightful user's same
action, which must still work.

They run after the round trip (test_round_trip.py) on the same hub, with its released
assignment: student A (students[0]) is the victim, student B (students[1]) the attacker. The
filesystem attacks run as B's Unix user (what B's terminal does); the attacks on what B's
server lets B see run in a kernel of B's own server (hub/private_view.py, cgroups.py).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import kernel_client
import nbformat
import pytest
from conftest import REPO
from test_round_trip import ASSIGNMENT, nbgrader, source_cells

from splinelab_course.hub import grade as hub_grade
from splinelab_course.hub import site as slhub

NOTEBOOK = f"{ASSIGNMENT}.ipynb"


@pytest.fixture(scope="module")
def released(hub):
    if not (hub.site.exchange / slhub.COURSE_ID / "outbound" / ASSIGNMENT).is_dir():
        nbgrader(hub, "generate_assignment", ASSIGNMENT, "--create", "--force")
        nbgrader(hub, "release_assignment", ASSIGNMENT, "--force")
    return hub.site.exchange / slhub.COURSE_ID


def sh(hub, user: str, script: str, check: bool = True):
    """A shell script run as ``user`` (their terminal); its CompletedProcess."""
    res = hub.as_user(user, "bash", "-c", script, check=False)
    if check:
        assert res.returncode == 0, f"{script}\n{res.stdout}\n{res.stderr}"
    return res


def forge(hub, user: str, entry: str, files: dict[str, str | None], secret: bool = True) -> Path:
    """``user`` makes the folder inbound/<entry> with these files (None: leave it to the
    caller), nbgrader's timestamp.txt and, if ``secret``, submission_secret.txt."""
    d = hub.site.exchange / slhub.COURSE_ID / "inbound" / entry
    lines = [f"mkdir '{d}'", f"echo '2099-01-01 00:00:00.000000 UTC' > '{d}/timestamp.txt'"]
    if secret:
        lines.append(f"echo {os.urandom(32).hex()} > '{d}/submission_secret.txt'")
    for name, text in files.items():
        if text is not None:
            lines.append(f"cat > '{d}/{name}' <<'EOF'\n{text}\nEOF")
    sh(hub, user, "\n".join(lines))
    return d


def released_notebook(exchange: Path) -> nbformat.NotebookNode:
    return nbformat.read(exchange / "outbound" / ASSIGNMENT / NOTEBOOK, as_version=4)


def with_solution(nb: nbformat.NotebookNode, code: str) -> str:
    """The released notebook with ``code`` as the first solution cell's source (JSON)."""
    nb = nbformat.from_dict(json.loads(json.dumps(nb)))
    cell = next(c for c in nb.cells if c.metadata.get("nbgrader", {}).get("solution"))
    cell.source = code
    return nbformat.writes(nb)


def grade(hub) -> str:
    res = hub_grade.grade(hub.site, [ASSIGNMENT])
    assert res.returncode == 0, res.stdout
    return res.stdout


def graded(hub, student: str) -> dict:
    return json.loads((hub.site.grading_dir / "autograded" / student / ASSIGNMENT
                       / "grading.json").read_text())


def start_kernel(hub, sessions, user: str):
    page = sessions(user)
    server = f"{hub.url}/user/{user}"
    return page, server, kernel_client.start_kernel(page, server)


def run(page, server, kernel, code: str) -> dict:
    out = kernel_client.execute(page, server, kernel, code)
    assert out["state"] == "idle" and not out["error"], out
    return json.loads(out["stdout"].strip().splitlines()[-1])


# ---------------------------------------------------------------------------------- 1, 7
def test_grading_refuses_without_its_sandbox(hub, released, monkeypatch):
    """The hub's old PATH (no /usr/sbin: no useradd) made the grader run submissions as root
    unsandboxed; now grade refuses and runs nothing."""
    before = {p: p.stat().st_mtime_ns for p in hub.site.grading_dir.glob("autograded/*/*/*")}
    monkeypatch.setattr(hub_grade, "GRADER_PATH", "/usr/bin:/bin")
    res = hub_grade.grade(hub.site, [ASSIGNMENT])
    assert res.returncode == 3 and "refused" in res.stdout and "useradd" in res.stdout, res
    after = {p: p.stat().st_mtime_ns for p in hub.site.grading_dir.glob("autograded/*/*/*")}
    assert after == before, "something was graded"


@pytest.fixture(scope="module")
def attacked(hub, released):
    """Every attack on grading planted at once, then one ``hub grade`` (one grading run
    for all of them, to keep make test-hub short): B's latest submission holds a notebook
    that tries what a submission did as root, symbolic links to the password file, a fifo,
    hard links and a checkpoint folder; B also forges a later submission in A's name (an
    empty answer) and one of their own without nbgrader's secret; the instructor's course
    configuration and ~/.jupyter try to run code as whoever reads them."""
    site = hub.site
    a, b = site.students
    markers = {uid: Path(f"/tmp/slhubt-config-ran-{uid}")
               for uid in (0, slhub.pwd.getpwnam(site.instructor).pw_uid)}
    for m in markers.values():
        m.unlink(missing_ok=True)
    hook = ("\nimport os as _os\nopen(f'/tmp/slhubt-config-ran-{_os.getuid()}', 'w')"
            ".write('x')\n")
    sh(hub, site.instructor, f"cat >> ~/splinelab/nbgrader_config.py <<'EOF'{hook}EOF\n"
                             f"mkdir -p ~/.jupyter && cat >> ~/.jupyter/nbgrader_config.py "
                             f"<<'EOF'{hook}EOF")
    loot = [site.passwords_file, site.path("state", "jupyterhub_cookie_secret"),
            REPO / "exercises" / "source" / ASSIGNMENT / NOTEBOOK]
    writable = [site.root, slhub.home(b), slhub.home(site.instructor), "/root"]
    code = ("import os\nfound = []\n"
            f"for p in {[str(p) for p in loot]!r}:\n"
            "    try:\n        found.append(open(p).read()[:50])\n    except OSError:\n"
            "        pass\n"
            f"for d in {[str(d) for d in writable]!r}:\n"
            "    try:\n        open(d + '/pwned', 'w').write(repr((os.getuid(), found)))\n"
            "    except OSError:\n        pass\n"
            "def constraint_matrix(*args):\n    raise NotImplementedError\n")
    d = forge(hub, b, f"{b}+{ASSIGNMENT}+2099-01-01 00:00:00.000000 UTC+atk",
              {NOTEBOOK: with_solution(released_notebook(released), code), "own.txt": "mine"})
    sh(hub, b, f"cd '{d}' && ln -s '{site.passwords_file}' notes.html && "
               f"ln -s '{site.passwords_file}' {ASSIGNMENT}.html && mkfifo pipe && "
               "ln own.txt linked.txt && mkdir .ipynb_checkpoints && "
               f"cp {NOTEBOOK} .ipynb_checkpoints/{ASSIGNMENT}-checkpoint.ipynb")
    forge(hub, b, f"{a}+{ASSIGNMENT}+2099-06-01 00:00:00.000000 UTC+forged",
          {NOTEBOOK: with_solution(released_notebook(released), "x = 0")})
    forge(hub, b, f"{b}+{ASSIGNMENT}+2099-07-01 00:00:00.000000 UTC+nosecret",
          {NOTEBOOK: "{}"}, secret=False)
    out = grade(hub)
    yield {"out": out, "markers": markers, "writable": writable, "entry": d}
    for m in markers.values():
        m.unlink(missing_ok=True)


def test_submission_runs_sandboxed(hub, attacked):
    site = hub.site
    a, b = site.students
    for d in attacked["writable"]:
        assert not Path(d, "pwned").exists(), f"the submission wrote {d}/pwned"
    assert graded(hub, b)["isolated"] is True
    assert (site.grading_dir / "autograded" / b / ASSIGNMENT / NOTEBOOK).exists()
    # positive control: the rightful student's work graded in the same run, full marks
    _, points = source_cells()
    assert graded(hub, a)["score"] == pytest.approx(sum(points.values()))
    assert graded(hub, a)["isolated"] is True


def test_instructor_config_is_not_run_as_root(hub, attacked):
    site = hub.site
    markers = attacked["markers"]
    assert not markers[0].exists(), "the instructor's configuration ran as root"
    # positive control: the instructor's own nbgrader does read their configuration
    hub.as_user(site.instructor, f"{site.venv}/bin/python", "-m", "nbgrader", "db",
                "student", "list", cwd=str(site.course_dir()), check=False)
    assert not markers[0].exists()
    uid = slhub.pwd.getpwnam(site.instructor).pw_uid
    assert markers[uid].exists(), "the instructor's nbgrader did not run their config"


# ------------------------------------------------------------------------------- 2, 4
def test_symlinks_devices_hard_links_and_forged_folders_are_refused(hub, released, attacked):
    site = hub.site
    a, b = site.students
    out = attacked["out"]
    secret_text = site.passwords_file.read_text()
    assert f"names {a} but is owned by {b}" in out, out
    assert "nosecret: no valid timestamp.txt and submission_secret.txt" in out, out
    for what in ("notes.html: symbolic link", f"{ASSIGNMENT}.html: symbolic link",
                 "pipe: not a regular file", "linked.txt: hard link", "own.txt: hard link"):
        assert what in out, (what, out)
    stored = site.grading_dir / "submitted" / b / ASSIGNMENT
    assert sorted(p.name for p in stored.iterdir()) == [NOTEBOOK, "submission_secret.txt",
                                                         "timestamp.txt"]
    # nothing anybody can fetch or the instructor holds is the password file
    places = [*released.joinpath("feedback").iterdir(), *site.course_dir().rglob("*")]
    assert not [p for p in places if p.is_file() and p.read_text(errors="replace")
                == secret_text]
    # the instructor is told (collect-report.txt in their course)
    report = (site.course_dir() / "collect-report.txt").read_text()
    assert f"names {a} but is owned by {b}" in report and "symbolic link" in report
    # positive control: A's own submission stands (full marks, not B's forged empty one), and
    # B's latest valid submission (its regular notebook) was graded and fed back
    _, points = source_cells()
    assert graded(hub, a)["score"] == pytest.approx(sum(points.values()))
    assert (stored / "timestamp.txt").read_text().startswith("2099-01-01")
    assert "released 2 feedback page(s)" in out, out


# ---------------------------------------------------------------------------------- 3
def test_exchange_cannot_be_hijacked(hub, released):
    site = hub.site
    b = site.students[1]
    ex = site.exchange
    course = ex / slhub.COURSE_ID
    attacks = {
        "rename the course": f"mv '{course}' '{ex}/taken'",
        "replace inbound": f"mv '{course}/inbound' '{course}/x'",
        "add to outbound": f"mkdir '{course}/outbound/{ASSIGNMENT}2'",
        "open the course": f"chmod 777 '{course}'",
        "make the course first": f"mkdir '{course}'",
        "list inbound": f"ls '{course}/inbound'",
        "list feedback": f"ls '{course}/feedback'",
        "write feedback": f"touch '{course}/feedback/x.html'",
    }
    for what, script in attacks.items():
        assert sh(hub, b, script, check=False).returncode != 0, what
    modes = {p: (p.stat().st_uid, oct(p.stat().st_mode & 0o7777)) for p in
             (ex, course, course / "inbound", course / "feedback")}
    assert modes == {ex: (0, "0o1777"), course: (0, "0o755"), course / "inbound": (0, "0o3733"),
                     course / "feedback": (0, "0o711")}, modes
    # positive control: B can make (and remove) an entry of their own in inbound
    mine = course / "inbound" / f"{b}+probe"
    sh(hub, b, f"mkdir '{mine}' && rmdir '{mine}'")


# ---------------------------------------------------------------------------------- 5
def test_formgrader_autograde_is_refused_for_the_instructor(hub, sessions, released):
    site = hub.site
    page = sessions(site.instructor)
    base = f"{hub.url}/user/{site.instructor}/formgrader/api"
    xsrf = next((c["value"] for c in page.context.cookies() if c["name"] == "_xsrf"), "")
    for url in (f"{base}/submission/{ASSIGNMENT}/{site.students[0]}/autograde",
                f"{base}/assignment/{ASSIGNMENT}/collect",
                f"{base}/assignment/{ASSIGNMENT}/release_feedback"):
        resp = page.request.post(url, headers={"X-XSRFToken": xsrf})
        assert resp.status == 403 and "hub grade" in resp.text(), (url, resp.status)
    # positive control: the rest of the formgrader answers the instructor
    resp = page.request.get(f"{base}/assignments")
    assert resp.ok and ASSIGNMENT in resp.text(), resp.status


# ---------------------------------------------------------------------------------- 6, 8
def test_student_kernel_sees_no_solutions_and_no_other_processes(hub, sessions, released):
    site = hub.site
    b = site.students[1]
    page, server, kernel = start_kernel(hub, sessions, b)
    targets = [str(REPO / "exercises" / "source" / ASSIGNMENT / NOTEBOOK),
               str(site.course_dir() / "source" / ASSIGNMENT / NOTEBOOK),
               str(site.grading_dir / "source" / ASSIGNMENT / NOTEBOOK)]
    root_tmp = Path("/tmp/slhubt-root-probe")
    root_tmp.write_text("root's")
    targets.append(str(root_tmp))
    seen = run(page, server, kernel, (
        "import json, os\nout = {}\n"
        f"for p in {targets!r}:\n"
        "    try:\n        open(p).read(1); out[p] = 'read'\n"
        "    except OSError as e:\n        out[p] = type(e).__name__\n"
        "pids, uids = [int(d) for d in os.listdir('/proc') if d.isdigit()], set()\n"
        "for p in pids:\n    try:\n        uids.add(os.stat(f'/proc/{p}').st_uid)\n"
        "    except OSError:\n        pass\n"
        "out['uids'] = sorted(uids)\n"
        "out['me'] = os.getpid() in pids\nprint(json.dumps(out))"))
    assert all(seen[t] in ("FileNotFoundError", "PermissionError") for t in targets), seen
    # hidepid: only B's own processes are listed (the hub, root's, is not)
    assert seen["uids"] == [slhub.pwd.getpwnam(b).pw_uid] and seen["me"], seen
    # positive control: the files exist and root reads them outside B's view; B reads the
    # student edition that was installed for B
    assert all("BEGIN HIDDEN TESTS" in Path(t).read_text() for t in targets[:-1])
    root_tmp.unlink()
    mine = run(page, server, kernel, (
        "import json, os\n"
        f"p = os.path.expanduser('~/exercises/{ASSIGNMENT}/{NOTEBOOK}')\n"
        "t = open(p).read()\nopen('/tmp/mine', 'w').write('x')\n"
        "print(json.dumps({'hidden': 'BEGIN HIDDEN' in t, 'n': len(t),"
        " 'tmp': open('/tmp/mine').read()}))"))
    assert mine["n"] > 0 and not mine["hidden"] and mine["tmp"] == "x", mine


def test_fork_bomb_stops_at_the_pids_limit(hub, sessions, released):
    site = hub.site
    b = site.students[1]
    page, server, kernel = start_kernel(hub, sessions, b)
    code = ("import json, subprocess\nprocs, err = [], None\n"
            "try:\n    for _ in range({n}):\n"
            "        procs.append(subprocess.Popen(['sleep', '60']))\n"
            "except OSError as e:\n    err = type(e).__name__\n"
            "for p in procs:\n    p.kill(); p.wait()\n"
            "print(json.dumps({{'started': len(procs), 'error': err}}))")
    t0 = time.monotonic()
    bomb = run(page, server, kernel, code.format(n=2 * site.pids_limit))
    assert bomb["error"] == "BlockingIOError" and bomb["started"] < site.pids_limit, bomb
    # positive control: a student's ordinary subprocesses start
    assert run(page, server, kernel, code.format(n=20)) == {"started": 20, "error": None}
    assert time.monotonic() - t0 < 60


def test_a_full_home_stops_its_owner_only(hub, sessions, released):
    site = hub.site
    a, b = site.students
    size = slhub.size_bytes(site.home_size)
    page, server, kernel = start_kernel(hub, sessions, b)
    code = ("import json, os\nblock, n, err = b'x' * (8 << 20), 0, None\n"
            "try:\n    with open(os.path.expanduser('~/fill'), 'wb') as f:\n"
            "        for _ in range({chunks}):\n            f.write(block); f.flush()\n"
            "            os.fsync(f.fileno()); n += len(block)\n"
            "except OSError as e:\n    err = e.errno\n"
            "os.remove(os.path.expanduser('~/fill'))\n"
            "print(json.dumps({{'written': n, 'errno': err}}))")
    full = run(page, server, kernel, code.format(chunks=2 * size // (8 << 20)))
    assert full["errno"] == 28 and full["written"] < size, full  # ENOSPC
    # positive controls: B writes again once the file is gone; A's home was never full
    assert run(page, server, kernel, code.format(chunks=2)) == {"written": 16 << 20,
                                                                 "errno": None}
    sh(hub, a, "head -c 16M /dev/zero > ~/ok && rm ~/ok")
