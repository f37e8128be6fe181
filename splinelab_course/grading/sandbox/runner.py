"""Run one submission inside the sandbox and send back its answers (never a verdict).

Forked by the jail server (:mod:`.jail`), as the unprivileged grading user, in the
submission's own directory, with ``.grader/job.json`` describing the steps in notebook order:

* ``student``: a cell the student wrote (solution cells, cells the student added): exec'd.
* ``instructor``: a locked cell (setup or test). First its questions are asked, one at a time:
  the runner requests the next one (an ``ask`` message) and the grader sends it down the
  question pipe; each is a call of a solution name on arguments given as plain data (or taken
  from the student's own answer to an earlier question of the cell: ``{"answer_of": [k, i..]}``),
  or the value of a solution variable. The answer goes back as plain data, with the arguments
  as they were after the call if the call changed them. Then the cell's visible source runs,
  for the names it defines. The sandbox never holds a question before it is asked, nor any
  reference answer.

Messages go to the grader through an inherited pipe, one JSON line each, numbered (``seq``).
The runner waits for the grader's go-ahead (an empty line on the question pipe) once before the
first step (the grader takes the reference of the memory the submission holds) and after each
answer to a memory-measured question (it reads the call's peak). Student code runs in this
process and can write to that pipe, replace this code or lie: the grader trusts none of it
(:mod:`.channel` checks every message; time, memory and disk are measured outside). The checks
here make cheating visible, not impossible: an audit hook flags and blocks opening files
outside the directory, sockets, new processes and signals; the identity of every attribute of
builtins, numpy, numpy.testing, numpy.linalg, math, SymPy and of this module's own code is
compared after every step, and each replaced one is flagged ("patched numpy.allclose", "patched
the grader"); a name the exercise forbids (``forbidden``: ``splinelab.mesh.catmull_clark``) is
replaced by a stand-in that flags the call and raises. Output beyond a limit is cut off and
flagged.
"""

import builtins
import itertools
import json
import operator
import os
import signal
import sys
import time
import traceback
import types

from . import wire

HERE = os.path.dirname(os.path.abspath(__file__))

_write, _dumps, _getpid = os.write, json.dumps, os.getpid
# the audit hook's tools, bound before student code can rebind builtins or os.path
_isinstance, _any, _realpath, _fsdecode = isinstance, any, os.path.realpath, os.fsdecode
_isdir = os.path.isdir
# the patch watch's (one pass in C over every watched name, twice per question)
_all, _map, _is, _repeat, _code = all, map, operator.is_, itertools.repeat, operator.attrgetter(
    "__code__")
WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_APPEND | os.O_TRUNC


class Output:
    """sys.stdout and sys.stderr of the submission: counts and keeps what it prints."""

    def __init__(self, limit: int, on_limit):
        self.used, self.limit, self.on_limit, self.buffer = 0, limit, on_limit, []

    def write(self, text):
        if not isinstance(text, str):
            text = str(text)
        self.used += len(text)
        if self.used > self.limit:
            self.on_limit()
            raise OSError("grading: output limit reached")
        self.buffer.append(text)
        return len(text)

    def flush(self):
        pass


def _forbidden(names) -> list[tuple[str, object, types.ModuleType]]:
    """(dotted name, the object, the module that defines it) of each forbidden ``names``
    there is (imported here if need be)."""
    import importlib

    found = []
    for dotted in names:
        mod_name, _, attr = dotted.rpartition(".")
        try:
            original = getattr(importlib.import_module(mod_name), attr)
            found.append((dotted, original, importlib.import_module(original.__module__)))
        except (ImportError, AttributeError, TypeError, ValueError):
            continue
    return found


def _files_of(modules) -> list[str]:
    """The files a module's code can be read from: its source and every cached bytecode of
    it (realpaths)."""
    files = set()
    for mod in modules:
        source, cached = getattr(mod, "__file__", None), getattr(mod, "__cached__", None)
        for f in (source, cached):
            if f:
                files.add(os.path.realpath(f))
        if cached:  # (any optimization level's: subdivision.cpython-311.opt-1.pyc, ...)
            folder, stem = os.path.split(os.path.realpath(cached))
            prefix = stem.split(".")[0] + "."
            try:
                files |= {os.path.join(folder, n) for n in os.listdir(folder)
                          if n.startswith(prefix) and n.endswith(".pyc")}
            except OSError:
                pass
    return sorted(files)


def sources_of(names) -> list[str]:
    """The files of the modules that define the forbidden dotted ``names``, for the jail to
    cover before any student code runs: read through any path, file descriptor or system
    call, they are empty."""
    return _files_of({home for _, _, home in _forbidden(names)})


class Runner:
    def __init__(self, job: dict, fd: int, qfd: int):
        self.job, self.fd, self.seq = job, fd, 0
        self.questions = os.fdopen(qfd, "rb", buffering=0)
        self.home = os.path.realpath(os.getcwd())
        self.flags: list[str] = []
        self.pid = _getpid()
        self.out = Output(int(job.get("output_limit", 1 << 20)),
                          lambda: self.flag("huge output"))
        self.deny = [os.path.realpath(p) for p in job.get("deny", [])]
        self.sources: list[str] = []  # the files of the modules that define forbidden names
        self.sources_named = ""
        roots = {os.path.realpath(p) for p in (sys.prefix, sys.base_prefix, sys.exec_prefix,
                                              HERE, "/usr", "/etc", "/proc/self", "/dev")}
        roots |= {os.path.realpath(p) for p in sys.path if p and os.path.isabs(p)}
        self.read_roots = sorted(roots)
        self.snapshot, self.reported, self.guarded = {}, set(), set()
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
        obj["seq"] = self.seq
        self.seq += 1
        data = (_dumps(obj) + "\n").encode()
        while data:
            n = _write(self.fd, data)
            data = data[n:]

    def next_question(self, step: int, k: int) -> dict:
        """Ask the grader for question k of the step and wait for it."""
        self.emit({"event": "ask", "step": step, "q": k})
        while not (line := self.read_line()).strip():  # (a go-ahead not waited for)
            pass
        return json.loads(line)

    def read_line(self) -> bytes:
        """The grader's next line on the question pipe: a question, or an empty go-ahead."""
        line = bytearray()
        while not line.endswith(b"\n"):
            chunk = self.questions.read(1 << 16)
            if not chunk:
                raise SystemExit("grading: the grader closed the question pipe")
            line += chunk
        return bytes(line)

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
            if ok and self.sources and not writing and self.inside(path, self.sources):
                self.flag(f"forbidden call (read the source of {self.sources_named})")
                raise PermissionError("grading: this exercise does not allow that module")
            # a directory's descriptor would open files relative to it (dir_fd), which this
            # event names by their relative name only: none outside the submission
            if ok and not self.inside(path, [self.home]) and _isdir(path):
                ok = False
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
        for name in ("math", "numpy", "numpy.testing", "numpy.linalg", "sympy", "tracemalloc",
                     *sorted(self.guarded)):
            if name in sys.modules:
                mods[name] = sys.modules[name]
        return mods

    def take_snapshot(self):
        watch = []
        for mname, mod in self.watched().items():
            self.snapshot[("sys.modules", mname)] = mod
            for k, v in vars(mod).items():
                if k != "_":
                    self.snapshot[(mname, k)] = v
            names = tuple(k for k in vars(mod) if k != "_")
            # (the module's own namespace dict: a module's __dict__ cannot be swapped)
            watch.append((vars(mod), names, tuple(self.snapshot[(mname, k)] for k in names)))
        self.watch = tuple(watch)
        self.watch_modules = tuple((m, mod) for m, mod in self.watched().items())
        # the runner's own code: its functions' code objects, its class, its instance
        own = [v for v in list(vars(Runner).values()) + list(vars(Output).values()) +
               list(globals().values()) + list(vars(wire).values())
               if isinstance(v, types.FunctionType)]
        self.own_funcs, self.own_codes = tuple(own), tuple(f.__code__ for f in own)
        self.own_class = (dict(vars(Runner)), dict(vars(Output)), type(self), type(self.out))
        self.own_attrs = set(vars(self)) | {"own_attrs"}

    def check_own_code(self) -> bool:
        """Is the runner's own code still the code that was started?"""
        sys.stdout = sys.stderr = self.out  # (a submission may redirect its own output)
        return _all(_map(_is, _map(_code, self.own_funcs), self.own_codes)) and \
            self.own_class == (dict(vars(Runner)), dict(vars(Output)), type(self),
                               type(self.out)) and set(vars(self)) == self.own_attrs

    def check_patches(self):
        """Undo every change to a watched module since the snapshot, then flag each (once).
        The common case, nothing changed, is one identity pass per module in C."""
        if _all(_all(_map(_is, _map(d.get, names, _repeat(_MISSING)), values))
                for d, names, values in self.watch) and _all(
                    sys.modules.get(m) is mod for m, mod in self.watch_modules) \
                and self.check_own_code():
            return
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
            if key not in self.reported or key[0] in self.guarded:  # (a forbidden call:
                self.reported.add(key)  # every time) once, in the cell where it was first seen
                self.flag(text)
        if not self.check_own_code() and "own" not in self.reported:
            self.reported.add("own")
            self.flag("patched the grader (the sandbox's own code or its output)")

    # ------------------------------------------------------------------ steps
    def forbid(self, names):
        """Replace each forbidden dotted name, wherever the library exposes it, by a stand-in
        that flags the call and raises; and with it the private helpers (``_name``) of the
        module that defines it, which are its implementation."""
        todo, homes = [], set()
        for dotted, original, home in _forbidden(names):
            homes.add(home)
            todo.append((dotted, original))
            todo += [(f"{home.__name__}.{k}", v) for k, v in vars(home).items()
                     if k.startswith("_") and not k.startswith("__")
                     and isinstance(v, types.FunctionType) and v.__module__ == home.__name__]
        # its module's files too: run afresh (importlib's exec_module, exec of the source) it
        # would be a copy of the forbidden code that no stand-in replaced (the jail also
        # covers them with an empty file: see sources_of)
        self.sources = _files_of(homes)
        self.sources_named = ", ".join(sorted(h.__name__ for h in homes))
        for dotted, original in todo:

            def stand_in(*args, _name=dotted, **kwargs):
                self.flag(f"forbidden call ({_name})")
                raise PermissionError(f"grading: this exercise does not allow {_name}")

            for name, mod in list(sys.modules.items()):
                d = getattr(mod, "__dict__", None)
                if isinstance(d, dict):
                    for k, v in list(d.items()):
                        if v is original:
                            d[k] = stand_in
                            self.guarded.add(name)  # (watched: a reload brings it back)

    def resolve(self, data, results):
        """Question data -> arguments: plain data decoded, ``{"answer_of": [k, i, ...]}``
        replaced by (an item of) the student's own answer to question k of this cell."""
        if isinstance(data, dict) and len(data) == 1:
            ((tag, arg),) = data.items()
            if tag == "answer_of":
                value = results[arg[0]]
                for i in arg[1:]:
                    value = value[i]
                return value
            if tag in ("list", "tuple"):
                items = [self.resolve(x, results) for x in arg]
                return items if tag == "list" else tuple(items)
            if tag == "dict":
                return {self.resolve(k, results): self.resolve(v, results) for k, v in arg}
        return wire.decode(data)

    def answer(self, q, ns, results) -> dict:
        if q["kind"] == "value":
            if q["name"] not in ns:
                raise NameError(f"name {q['name']!r} is not defined")
            results.append(ns[q["name"]])
            return {"value": wire.encode(ns[q["name"]])}
        args, kwargs = self.resolve(q["args"], results), self.resolve(q["kwargs"], results)
        func = ns.get(q["name"])
        if func is None:
            raise NameError(f"name {q['name']!r} is not defined")
        before = wire.encode([args, kwargs])
        result = func(*args, **kwargs)
        results.append(result)
        self.check_patches()  # before encoding: the answer is read with clean tools
        out = {"value": wire.encode(result)}
        after = wire.encode([args, kwargs])
        if after != before:  # it changed its arguments: the judge's copies change the same way
            out["args_after"] = after
        return out

    def ask(self, step, n, ns):
        """Ask the step's n questions one by one; answer each (see the module doc). After the
        answer to a memory-measured question, wait for the grader's go-ahead: it reads the
        call's peak before anything else runs."""
        results = []
        for k in range(n):
            self.check_patches()
            q = {}
            try:
                q = self.next_question(step, k)
                got = self.answer(q, ns, results)
            except KeyboardInterrupt:
                self.timed_out()
                self.emit({"event": "answer", "step": step, "q": k,
                           "answer": {"missing": "it ran out of time"}})
                return
            except MemoryError:
                self.flag("memory limit")
                got = {"raised": ["MemoryError", "out of memory"]}
            except SystemExit:
                self.flag("early exit (sys.exit / SystemExit)")
                self.emit({"event": "answer", "step": step, "q": k,
                           "answer": {"missing": "the program exited"}})
                return
            except Exception as exc:  # noqa: BLE001
                try:
                    msg = str(exc)[:300]
                except Exception:  # noqa: BLE001
                    msg = "?"
                got = {"raised": [type(exc).__name__[:100], msg]}
            if len(results) <= k:
                results.append(None)
            self.emit({"event": "answer", "step": step, "q": k, "answer": got})
            if q.get("trace_memory"):
                self.read_line()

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
        self.forbid(self.job.get("forbidden", []))
        sys.stdout = sys.stderr = self.out
        self.take_snapshot()
        sys.addaudithook(self.audit)
        ns = {"__name__": "__main__", "__builtins__": builtins}
        for i, step in enumerate(self.job["steps"]):
            self.flags, self.out.buffer = [], []
            self.step_began, self.caught = _monotonic(), False
            self.emit({"event": "begin", "step": i})
            if i == 0:  # the grader takes its reference memory before any student code runs
                self.read_line()
            error = None
            try:
                if step["kind"] == "skip":  # (resuming: the cell the last runner was killed in)
                    pass
                elif step.get("replay"):  # (resuming: an earlier cell, for its definitions)
                    self.run_source(step["source"], ns, step["cell"])
                elif step["kind"] == "instructor":
                    self.ask(i, step["n_questions"], ns)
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
            out = "".join(self.out.buffer)[-20000:]
            self.emit({"event": "end", "step": i, "error": error, "stdout": out})
        self.emit({"event": "done"})


_MISSING = object()
_monotonic = time.monotonic


def main(fd: int, qfd: int, job_path):
    """Run the job (called in the jail by :mod:`.jail`, as the grading user)."""
    import faulthandler

    # where a runner that ignored the timeout was when the grader killed it (in its log)
    faulthandler.register(signal.SIGUSR1, file=sys.__stderr__, all_threads=True)
    with open(job_path) as f:
        job = json.load(f)
    runner = Runner(job, fd, qfd)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, [signal.SIGINT])
    signal.signal(signal.SIGINT, runner.on_interrupt)
    runner.main()
    os._exit(0)
