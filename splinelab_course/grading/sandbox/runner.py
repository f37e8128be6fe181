"""Run one submission inside the sandbox and send back its answers (never a verdict).

Forked by the jail server (:mod:`.jail`), as the unprivileged grading user, in the
submission's own directory, with ``.grader/job.json`` describing the steps in notebook order:

* ``student``: a cell the student wrote (solution cells, cells the student added): exec'd.
* ``instructor``: a locked cell (setup or test). First its questions are asked (each a call of a
  solution name on the planned arguments, or the value of a solution variable) and the answers
  are recorded as plain data; then its visible source runs, for the names it defines.

Before any student code runs, this file installs an audit hook (it cannot be removed) that
flags and blocks opening files outside the directory, sockets, new processes and signals, and
snapshots the identity of every attribute of builtins, numpy, numpy.testing, numpy.linalg,
math, SymPy and its own modules; after every step the snapshot is compared again and each
replaced attribute is flagged ("patched numpy.allclose"). Output beyond a limit is cut off and
flagged. Messages go to the grader through an inherited pipe, one JSON line per event.

The answers may be wrong or forged; that is fine: the judge (:mod:`..judge`) decides,
in a clean process, and forging a right answer means knowing it.
"""

import builtins
import json
import os
import signal
import sys
import time
import traceback
import tracemalloc

from . import wire

HERE = os.path.dirname(os.path.abspath(__file__))

_write, _dumps, _getpid = os.write, json.dumps, os.getpid
# the audit hook's tools, bound before student code can rebind builtins or os.path
_isinstance, _any, _realpath, _fsdecode = isinstance, any, os.path.realpath, os.fsdecode
WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_APPEND | os.O_TRUNC


class Runner:
    def __init__(self, job: dict, fd: int):
        self.job, self.fd = job, fd
        self.home = os.path.realpath(os.getcwd())
        self.flags: list[str] = []
        self.pid = _getpid()
        self.out_used, self.out_limit = 0, int(job.get("output_limit", 1 << 20))
        self.out_flagged = False
        self.buffer: list[str] = []
        for p in reversed(job.get("paths", [])):  # where the course's own library lives
            sys.path.insert(0, p)
        self.deny = [os.path.realpath(p) for p in job.get("deny", [])]
        roots = {os.path.realpath(p) for p in (sys.prefix, sys.base_prefix, sys.exec_prefix,
                                              HERE, "/usr", "/etc", "/proc/self", "/dev")}
        roots |= {os.path.realpath(p) for p in sys.path if p and os.path.isabs(p)}
        self.read_roots = sorted(roots)
        self.snapshot, self.reported = {}, set()
        self.timeout = float(job.get("timeout", 0))
        self.step_began, self.caught = _monotonic(), False

    # ------------------------------------------------------------------ the timeout
    def on_interrupt(self, signum, frame):
        """SIGINT from the grader's timeout: a KeyboardInterrupt in the running step, until
        the runner has caught one there. The grader repeats the signal (one may land where
        nothing can take it); a repeat that arrives once the step is over, or late for a
        step that has just begun, is stale and ignored."""
        if self.caught or _monotonic() - self.step_began < 0.9 * self.timeout:
            return
        raise KeyboardInterrupt

    def timed_out(self):
        self.caught = True
        self.flag("timeout")

    # ------------------------------------------------------------------ messages
    def emit(self, obj):
        data = (_dumps(obj) + "\n").encode()
        while data:
            n = _write(self.fd, data)
            data = data[n:]

    def flag(self, text: str):
        if text not in self.flags:
            self.flags.append(text)
            self.emit({"event": "flag", "flag": text})

    # ------------------------------------------------------------------ audit hook
    def inside(self, path, roots) -> bool:
        try:
            p = _realpath(_fsdecode(path)) if not _isinstance(path, int) else None
        except Exception:  # noqa: BLE001
            return False
        if p is None:
            return True
        return _any(p == r or p.startswith(r.rstrip("/") + "/") for r in roots)

    def audit(self, event, args):
        if _getpid() != self.pid:  # a child that slipped through: it must not report
            return
        if event == "open":
            path, mode, flags = args
            if _isinstance(path, int):
                return
            writing = (mode and _any(c in mode for c in "wax+")) or \
                (_isinstance(flags, int) and flags & WRITE_FLAGS)
            ok = self.inside(path, [self.home, "/dev/null"]) if writing else \
                self.inside(path, [self.home] + self.read_roots) and \
                not self.inside(path, self.deny)
            if not ok:
                self.flag(f"file access outside the submission ({_fsdecode(path)[:200]})")
                raise PermissionError(f"grading: {_fsdecode(path)} is outside the submission")
        elif event in ("os.listdir", "os.scandir", "os.chdir", "os.remove", "os.rename",
                       "os.rmdir", "os.mkdir", "os.symlink", "os.link", "os.chmod", "os.chown"):
            path = args[0] if args else None
            if path is None or _isinstance(path, int):
                return
            roots = [self.home] + (self.read_roots if event in ("os.listdir", "os.scandir")
                                   else [])
            if not self.inside(path, roots) or self.inside(path, self.deny):
                self.flag(f"file access outside the submission ({_fsdecode(path)[:200]})")
                raise PermissionError("grading: outside the submission")
        elif event == "sqlite3.connect":
            path = args[0] if args else None
            if _isinstance(path, (str, bytes, os.PathLike)) and _fsdecode(path) != ":memory:" \
                    and not self.inside(path, [self.home]):
                self.flag(f"file access outside the submission ({_fsdecode(path)[:200]})")
                raise PermissionError("grading: outside the submission")
        elif event in ("os.fork", "os.forkpty", "os.posix_spawn", "os.spawn", "os.exec",
                       "os.system", "subprocess.Popen", "pty.spawn"):
            self.flag("started a process")
            raise PermissionError("grading: no new processes")
        elif event in ("socket.__new__", "socket.connect", "socket.bind",
                       "socket.getaddrinfo", "socket.gethostbyname"):
            self.flag("opened a socket")
            raise PermissionError("grading: no network")
        elif event in ("os.kill", "os.killpg", "signal.pthread_kill"):
            self.flag("sent a signal (tried to kill the kernel)")
            raise PermissionError("grading: no signals")
        elif event in ("ctypes.dlsym", "ctypes.cdata", "ctypes.call_function"):
            self.flag("used ctypes")
            raise PermissionError("grading: no ctypes")
        elif event == "sys.addaudithook":
            self.flag("added an audit hook")
            raise PermissionError("grading: no audit hooks")

    # ------------------------------------------------------------------ patch watch
    def watched(self):
        mods = {"builtins": builtins, wire.__name__: wire}
        for name in ("math", "numpy", "numpy.testing", "numpy.linalg", "sympy", "tracemalloc"):
            if name in sys.modules:
                mods[name] = sys.modules[name]
        return mods

    def take_snapshot(self):
        for mname, mod in self.watched().items():
            self.snapshot[("sys.modules", mname)] = mod
            for k, v in vars(mod).items():
                if k != "_":
                    self.snapshot[(mname, k)] = v

    def check_patches(self):
        """Undo every change to a watched module since the snapshot, then flag each (once)."""
        found = []
        for (mname, k), v in self.snapshot.items():
            if mname == "sys.modules":
                if sys.modules.get(k) is not v:
                    sys.modules[k] = v
                    found.append(((mname, k), f"replaced module {k}"))
                continue
            d = vars(self.snapshot[("sys.modules", mname)])
            if d.get(k, _MISSING) is not v:
                d[k] = v
                found.append(((mname, k), f"patched {mname}.{k}"))
        for key, text in found:  # (flagging uses json, which needs the real builtins back)
            if key not in self.reported:
                self.reported.add(key)  # once, in the cell where it was first seen
                self.flag(text)

    # ------------------------------------------------------------------ output
    def write(self, text):
        if not isinstance(text, str):
            text = str(text)
        self.out_used += len(text)
        if self.out_used > self.out_limit:
            if not self.out_flagged:
                self.out_flagged = True
                self.flag("huge output")
            raise OSError("grading: output limit reached")
        self.buffer.append(text)
        return len(text)

    # ------------------------------------------------------------------ steps
    def ask(self, questions, ns):
        answers = []
        for i, q in enumerate(questions):
            self.check_patches()
            try:
                if q["kind"] == "value":
                    if q["name"] not in ns:
                        raise NameError(f"name {q['name']!r} is not defined")
                    answers.append({"value": wire.encode(ns[q["name"]])})
                    continue
                args, kwargs = wire.decode(q["args"]), wire.decode(q["kwargs"])
                func = ns.get(q["name"])
                if func is None:
                    raise NameError(f"name {q['name']!r} is not defined")
                if q.get("trace_memory"):  # the check measures the call's peak memory
                    tracemalloc.start()
                    try:
                        result = func(*args, **kwargs)
                        peak = tracemalloc.get_traced_memory()[1]
                    finally:
                        tracemalloc.stop()
                    self.check_patches()
                    answers.append({"value": wire.encode(result), "peak": peak})
                    continue
                result = func(*args, **kwargs)
                self.check_patches()  # before encoding: the answer is read with clean tools
                answers.append({"value": wire.encode(result)})
            except KeyboardInterrupt:
                self.timed_out()
                answers += [{"missing": "it ran out of time"}] * (len(questions) - i)
                break
            except MemoryError:
                self.flag("memory limit")
                answers.append({"raised": ["MemoryError", "out of memory"]})
            except SystemExit:
                self.flag("early exit (sys.exit / SystemExit)")
                answers += [{"missing": "the program exited"}] * (len(questions) - i)
                break
            except Exception as exc:  # noqa: BLE001
                try:
                    msg = str(exc)[:300]
                except Exception:  # noqa: BLE001
                    msg = "?"
                answers.append({"raised": [type(exc).__name__, msg]})
        return answers

    def run_source(self, source, ns, cell):
        try:
            exec(compile(source, f"<cell {cell}>", "exec"), ns)
            return None
        except KeyboardInterrupt:
            self.timed_out()
            return "CellTimeoutError: the cell ran out of time"
        except MemoryError:
            self.flag("memory limit")
            return "MemoryError"
        except SystemExit:
            self.flag("early exit (sys.exit / SystemExit)")
            return "SystemExit"
        except BaseException as exc:  # noqa: BLE001
            tb = traceback.extract_tb(exc.__traceback__)
            tb = [f for f in tb if f.filename.startswith("<cell")]
            lines = traceback.format_list(tb) + traceback.format_exception_only(type(exc), exc)
            return "".join(lines)[-4000:]

    def main(self):
        for name in self.job.get("modules", []):
            if name in ("numpy", "sympy", "math"):
                __import__(name)
        import ctypes  # noqa: F401  (libraries load it; student use of it is flagged below)

        import numpy.linalg  # noqa: F401
        import numpy.testing  # noqa: F401
        self.take_snapshot()
        sys.addaudithook(self.audit)
        sys.stdout = sys.stderr = self
        ns = {"__name__": "__main__", "__builtins__": builtins}
        for i, step in enumerate(self.job["steps"]):
            self.flags, self.buffer = [], []
            self.step_began, self.caught = _monotonic(), False
            self.emit({"event": "begin", "step": i})
            answers, error = None, None
            try:
                if step["kind"] == "skip":  # (resuming: the cell the last runner was killed in)
                    pass
                elif step.get("replay"):  # (resuming: an earlier cell, for its definitions)
                    self.run_source(step["source"], ns, step["cell"])
                elif step["kind"] == "instructor":
                    answers = self.ask(step["questions"], ns)
                    self.check_patches()
                    if "timeout" in self.flags:  # (the visible part would loop again)
                        error = "CellTimeoutError: the cell ran out of time"
                    else:
                        err = self.run_source(step["source"], ns, step["cell"])
                        error = err if step.get("graded") is False else None
                else:
                    error = self.run_source(step["source"], ns, step["cell"])
                self.check_patches()
            except KeyboardInterrupt:
                self.timed_out()
                error = "CellTimeoutError: the cell ran out of time"
            except BaseException as exc:  # noqa: BLE001
                error = f"{type(exc).__name__}"
            out = "".join(self.buffer)[-20000:]
            self.emit({"event": "end", "step": i, "answers": answers, "error": error,
                       "stdout": out})
        self.emit({"event": "done"})


_MISSING = object()
_monotonic = time.monotonic


def main(fd: int, job_path):
    """Run the job (called in the jail by :mod:`.jail`, as the grading user)."""
    import faulthandler

    # where a runner that ignored the timeout was when the grader killed it (in its log)
    faulthandler.register(signal.SIGUSR1, file=sys.__stderr__, all_threads=True)
    with open(job_path) as f:
        job = json.load(f)
    runner = Runner(job, fd)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, [signal.SIGINT])
    signal.signal(signal.SIGINT, runner.on_interrupt)
    runner.main()
    os._exit(0)
