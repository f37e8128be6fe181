"""The deployment files, parsed and checked without a network, Docker or Kubernetes.

- deploy/kubernetes/Dockerfile: statically (Docker is not available on the test machine): a
  pinned base image, one non-editable install of exactly splinelab[lab,hub,grading], a
  non-root user, every COPY source present and let through by its Dockerfile.dockerignore.
- deploy/kubernetes/z2jh-values.yaml: merged over the chart's default values and validated
  against the chart's values schema (both vendored in tests/hub/z2jh/, see its README), plus
  what the course needs (the exchange volume where the image's nbgrader looks, culling,
  per-user limits, a uid per user); the hub's extraConfig runs against a stand-in spawner.
- deploy/one-machine/jupyterhub_config.py: loaded by traitlets with a stand-in site.json;
  ports in the project's range, PAM, no admins; the spawner's port picking skips a busy port.
"""

from __future__ import annotations

import copy
import fnmatch
import json
import os
import re
import shlex
import socket
import stat
import sys
from pathlib import Path
from types import SimpleNamespace

import jsonschema
import pytest
import yaml

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
DEPLOY = REPO / "deploy" / "kubernetes"
ONE_MACHINE = REPO / "deploy" / "one-machine"
from splinelab_course.hub import site as slhub  # noqa: E402

PORT_RANGE = range(9200, 9300)


# ------------------------------------------------------------------------------ Dockerfile
def dockerfile_instructions(path: Path) -> list[tuple[str, str]]:
    """(INSTRUCTION, arguments) with continuation lines joined and comments dropped."""
    out, buf = [], ""
    for line in path.read_text().splitlines():
        if not buf and (not line.strip() or line.lstrip().startswith("#")):
            continue
        buf += line.rstrip()
        if buf.endswith("\\"):
            buf = buf[:-1] + " "
            continue
        word, _, rest = buf.strip().partition(" ")
        out.append((word.upper(), rest.strip()))
        buf = ""
    return out


def dockerignore_allows(path: str, patterns: list[str]) -> bool:
    """Docker's rule: the last matching pattern wins; ``!`` re-includes."""
    allowed = True
    for pat in patterns:
        neg = pat.startswith("!")
        pat = pat[1:] if neg else pat
        pat = pat.rstrip("/")
        if (fnmatch.fnmatch(path, pat) or path.startswith(pat + "/")
                or fnmatch.fnmatch(path, pat.replace("**/", ""))):
            allowed = neg
    return allowed


@pytest.fixture(scope="module")
def docker():
    return dockerfile_instructions(DEPLOY / "Dockerfile")


def test_dockerfile_base_image_is_pinned_and_slim(docker):
    froms = [args for ins, args in docker if ins == "FROM"]
    assert len(froms) == 1
    image = froms[0].split()[0]
    name, _, tag = image.partition(":")
    assert name == "python" and re.fullmatch(r"3\.1[1-9]-slim(-\w+)?", tag), image


def test_dockerfile_installs_exactly_lab_and_hub_extras(docker):
    runs = " && ".join(args for ins, args in docker if ins == "RUN")
    installs = re.findall(r"pip install ([^&;]+)", runs)
    assert len(installs) == 1, installs
    args = shlex.split(installs[0])
    # not editable, no extra packages; grading: the Job's autograde and feedback steps
    assert args == ["/tmp/splinelab[lab,hub,grading]"], args
    # the hub extra is the student side only: jupyterhub-singleuser and nbgrader
    import tomllib

    extras = tomllib.loads((REPO / "pyproject.toml").read_text())["project"][
        "optional-dependencies"]
    names = {re.split(r"[<>=!\[ ]", req)[0] for req in extras["hub"]}
    assert names == {"jupyterhub", "nbgrader"}, extras["hub"]
    assert all(re.search(r">=\d", req) for req in extras["hub"]), "lower bounds"


def test_dockerfile_copies_only_what_exists_and_is_sent(docker):
    patterns = [ln.strip() for ln in (DEPLOY / "Dockerfile.dockerignore").read_text()
                .splitlines() if ln.strip() and not ln.startswith("#")]
    copies = [shlex.split(args) for ins, args in docker if ins == "COPY"]
    assert copies
    for words in copies:
        sources = [w for w in words[:-1] if not w.startswith("--")]
        for src in sources:
            matches = list(REPO.glob(src)) if "*" in src else [REPO / src]
            assert matches and all(m.exists() for m in matches), src
            for m in matches:
                files = [m] if m.is_file() else [f for f in m.rglob("*") if f.is_file()]
                for f in files:
                    rel = str(f.relative_to(REPO))
                    assert dockerignore_allows(rel, patterns), f"{rel} is not sent"
    # and the context leaves out what students must not get
    for secret in ("exercises/source/hermite_basis/hermite_basis.ipynb", "tests/conftest.py",
                   "exercises/src/hermite_basis.py"):
        assert not dockerignore_allows(secret, patterns), secret


def test_dockerfile_runs_as_non_root_with_singleuser(docker):
    users = [args for ins, args in docker if ins == "USER"]
    assert users and users[-1] not in ("root", "0")
    last = [ins for ins, _ in docker]
    assert last.index("USER") > max(i for i, ins in enumerate(last) if ins == "RUN")
    cmd = json.loads(next(args for ins, args in docker if ins == "CMD"))
    assert cmd == ["jupyterhub-singleuser"]
    entry = json.loads(next(args for ins, args in docker if ins == "ENTRYPOINT"))
    script = DEPLOY / Path(entry[0]).name
    assert script.exists() and script.stat().st_mode & stat.S_IXUSR
    text = script.read_text()
    assert 'exec "$@"' in text and "/etc/passwd" in text
    for ins, args in docker:  # hadolint-like rules
        assert ins != "ADD", "COPY, not ADD"
        assert not (ins == "RUN" and re.search(r"\bsudo\b|pip install -e|curl .*\| *sh", args))


def dockerfile_exchange(docker) -> str:
    runs = " ".join(args for ins, args in docker if ins == "RUN")
    return re.search(r"--exchange (\S+)", runs).group(1)


# ------------------------------------------------------------------------- Helm values
SCHEMA = json.loads((HERE / "z2jh" / "values.schema.json").read_text())


def deep_merge(base: dict, over: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(
            out.get(k), dict) else v
    return out


@pytest.fixture(scope="module")
def values():
    return yaml.safe_load((DEPLOY / "z2jh-values.yaml").read_text())


@pytest.fixture(scope="module")
def merged(values):
    defaults = yaml.safe_load((HERE / "z2jh" / "values.yaml").read_text())
    return deep_merge(defaults, values)


def test_values_validate_against_the_chart_schema(merged):
    jsonschema.validate(merged, SCHEMA)


def test_schema_rejects_a_misspelled_key(merged):
    bad = copy.deepcopy(merged)
    bad["singleuser"]["memroy"] = bad["singleuser"].pop("memory")
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, SCHEMA)


def to_bytes(size: str | int) -> float:
    m = re.fullmatch(r"([\d.]+)\s*([KMGT]i?)?", str(size))
    assert m, size
    unit = {"K": 1e3, "M": 1e6, "G": 1e9, "T": 1e12, "Ki": 2**10, "Mi": 2**20, "Gi": 2**30,
            "Ti": 2**40}.get(m[2], 1)
    return float(m[1]) * unit


def test_values_carry_the_course_needs(values, docker):
    su = values["singleuser"]
    assert "k8s-singleuser-sample" not in su["image"]["name"]
    assert su["image"]["tag"] not in ("", "latest")
    # per-user limits, guarantee below limit
    assert 0 < to_bytes(su["memory"]["guarantee"]) <= to_bytes(su["memory"]["limit"])
    assert 0 < float(su["cpu"]["guarantee"]) <= float(su["cpu"]["limit"])
    # culling
    assert values["cull"]["enabled"] and 0 < values["cull"]["timeout"] <= 4 * 3600
    # the exchange volume, mounted where the image's nbgrader configuration looks
    mounts = {m["name"]: m["mountPath"] for m in su["storage"]["extraVolumeMounts"]}
    vols = {v["name"]: v for v in su["storage"]["extraVolumes"]}
    assert mounts["nbgrader-exchange"] == dockerfile_exchange(docker)
    claim = vols["nbgrader-exchange"]["persistentVolumeClaim"]["claimName"]
    pvc = yaml.safe_load((DEPLOY / "exchange-pvc.yaml").read_text())
    assert pvc["kind"] == "PersistentVolumeClaim" and pvc["metadata"]["name"] == claim
    assert pvc["spec"]["accessModes"] == ["ReadWriteMany"]
    # hub and proxy have resource limits
    for part in (values["hub"], values["proxy"]["chp"]):
        assert to_bytes(part["resources"]["limits"]["memory"]) >= to_bytes(
            part["resources"]["requests"]["memory"])


def run_extra_config(values: dict) -> SimpleNamespace:
    """The hub's extraConfig run against a stand-in ``c`` and ``z2jh.get_config`` (the chart's
    reader of ``custom`` values)."""
    import types

    def get_config(key, default=None):
        node = values
        for part in key.split("."):
            node = node.get(part, {}) if isinstance(node, dict) else {}
        return node if node != {} else default

    z2jh = types.ModuleType("z2jh")
    z2jh.get_config = get_config
    c = SimpleNamespace(KubeSpawner=SimpleNamespace())
    saved = sys.modules.get("z2jh")
    sys.modules["z2jh"] = z2jh
    try:
        for name, code in values["hub"]["extraConfig"].items():
            exec(compile(code, f"extraConfig.{name}", "exec"), {"c": c})
    finally:
        sys.modules.pop("z2jh")
        if saved is not None:
            sys.modules["z2jh"] = saved
    return c


def instructor_uid(values) -> int:
    return int(values["custom"]["splinelab"]["instructorUid"])


def test_extra_config_gives_each_user_a_uid_and_a_role(values):
    hook = run_extra_config(values).KubeSpawner.pre_spawn_hook
    instructor = values["custom"]["splinelab"]["instructor"]
    spawned = {}
    for uid, name in enumerate([instructor, "anna", "ben"], start=1):
        sp = SimpleNamespace(user=SimpleNamespace(id=uid, name=name), uid=1000, environment={})
        hook(sp)
        spawned[name] = sp
    assert len({sp.uid for sp in spawned.values()}) == 3
    assert spawned[instructor].uid == instructor_uid(values)
    # the instructor's uid is configured, not a placeholder; below every student's
    assert 1000 < instructor_uid(values) < min(spawned[n].uid for n in ("anna", "ben"))
    assert all(spawned[n].uid >= 10000 for n in ("anna", "ben"))
    roles = {n: sp.environment["JUPYTER_CONFIG_PATH"] for n, sp in spawned.items()}
    assert roles == {instructor: "/etc/splinelab/instructor", "anna": "/etc/splinelab/student",
                     "ben": "/etc/splinelab/student"}
    assert not any("PYTHONPATH" in sp.environment for sp in spawned.values())


def test_exchange_layout_gives_outbound_to_the_configured_instructor(values):
    [init] = values["singleuser"]["initContainers"]
    env = {e["name"]: e["value"] for e in init["env"]}
    assert int(env["INSTRUCTOR_UID"]) == instructor_uid(values)
    script = " ".join(init["command"])
    assert 'chown "$INSTRUCTOR_UID:$INSTRUCTOR_UID" splinelab/outbound' in script
    assert "CHANGE-ME" not in script and "10001" not in script
    ctx = init["securityContext"]
    assert ctx["capabilities"]["drop"] == ["ALL"] and set(ctx["capabilities"]["add"]) <= {
        "CHOWN", "FOWNER"}
    assert ctx["allowPrivilegeEscalation"] is False


# ------------------------------------------------------------------- the local hub config
@pytest.fixture
def hub_config(tmp_path, monkeypatch):
    site = slhub.Site(root=str(tmp_path), prefix="slhubx-", students=["slhubx-student1"],
                      venv="/opt/venv", proxy="/usr/bin/true")
    site.save()
    monkeypatch.setenv("SPLINELAB_HUB_ROOT", str(tmp_path))
    from traitlets.config.loader import PyFileConfigLoader

    loader = PyFileConfigLoader("jupyterhub_config.py", path=str(ONE_MACHINE))
    return loader.load_config(), site


def test_hub_config_binds_localhost_in_the_port_range(hub_config):
    c, site = hub_config
    assert c.JupyterHub.ip == "127.0.0.1" and c.JupyterHub.hub_ip == "127.0.0.1"
    ports = [c.JupyterHub.port, c.JupyterHub.hub_port,
             int(c.ConfigurableHTTPProxy.api_url.rsplit(":", 1)[1])]
    lo, hi = c.PortRangeSpawner.port_range
    assert all(p in PORT_RANGE for p in [*ports, lo, hi]) and lo <= hi
    assert len(set(ports)) == 3 and not any(lo <= p <= hi for p in ports)
    assert c.JupyterHub.authenticator_class == "pam"  # real passwords, not the dummy one
    assert c.Authenticator.admin_users == set()
    assert c.Authenticator.allowed_users == {"slhubx-instructor", "slhubx-student1"}
    assert c.Spawner.cmd == ["/opt/venv/bin/jupyterhub-singleuser"]


def test_port_range_spawner_skips_a_busy_port(hub_config):
    c, _ = hub_config
    cls = c.JupyterHub.spawner_class
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        port = busy.getsockname()[1]
        sp = cls.__new__(cls)
        object.__setattr__(sp, "_trait_values", {"port_range": (port, port + 1), "ip": ""})
        sp.user = SimpleNamespace(name="u1")
        cls._taken.clear()
        assert sp._pick_port() == port + 1
        other = cls.__new__(cls)
        object.__setattr__(other, "_trait_values", {"port_range": (port, port + 1), "ip": ""})
        other.user = SimpleNamespace(name="u2")
        with pytest.raises(RuntimeError, match="no free port"):
            other._pick_port()  # port + 1 is reserved for u1, port is busy
        cls._taken.clear()


def test_role_config_hides_grading_tools_from_students(tmp_path):
    for role in ("student", "instructor"):
        slhub.write_role_config(tmp_path, role, "/x/exchange", "/home/i/splinelab")
    def page_config(role):
        f = tmp_path / role / "labconfig" / "page_config.json"
        return json.loads(f.read_text()) if f.exists() else {"disabledExtensions": {}}

    page = {r: page_config(r) for r in ("student", "instructor")}
    assert set(page["student"]["disabledExtensions"]) == {
        "@jupyter/nbgrader:formgrader", "@jupyter/nbgrader:course-list",
        "@jupyter/nbgrader:create-assignment"}
    assert not any(k.startswith("@jupyter/nbgrader") and v
                   for k, v in page["instructor"]["disabledExtensions"].items())
    server = json.loads((tmp_path / "student" / "jupyter_server_config.json").read_text())
    assert server["ServerApp"]["jpserver_extensions"][
        "nbgrader.server_extensions.formgrader"] is False
    culling = json.loads((tmp_path / "student" / "jupyter_server_config.d"
                          / "splinelab-hub.json").read_text())
    assert 0 < culling["MappingKernelManager"]["cull_idle_timeout"] <= 4 * 3600
    for role, root in (("student", None), ("instructor", "/home/i/splinelab")):
        from traitlets.config.loader import PyFileConfigLoader

        cfg = PyFileConfigLoader("nbgrader_config.py", path=str(tmp_path / role)).load_config()
        assert cfg.Exchange.root == "/x/exchange" and cfg.CourseDirectory.course_id == "splinelab"
        assert cfg.CourseDirectory.get("root") == root
        # students' fetched work lands where the lessons point: ~/exercises/<a>/<a>.ipynb
        work = cfg.Exchange.get("assignment_dir")
        assert work == (os.path.expanduser("~/exercises") if role == "student" else None)


def test_make_and_ci_run_the_hub_test():
    make = (REPO / "Makefile").read_text()
    for target in ("hub", "test-hub", "hub-env", "hub-down"):
        assert re.search(rf"^{target}:", make, re.M), target
    # (a step may set environment variables first: VAR=value make target)
    steps = [re.sub(r"^(\w+=\S*\s+)*", "", ln.strip())
             for ln in (REPO / ".ci" / "run").read_text().splitlines()]
    steps = [s for s in steps if s.startswith("make ")]
    assert steps[-2:] == ["make test-ui", "make test-hub"]
    assert os.access(REPO / ".ci" / "run", os.X_OK)


# ------------------------------------------------------------- the sharded autograde Job
@pytest.fixture(scope="module")
def grading_job():
    return yaml.safe_load((DEPLOY / "grading-job.yaml").read_text())


def job_containers(job) -> dict[str, dict]:
    spec = job["spec"]["template"]["spec"]
    return {c["name"]: c for c in [*spec.get("initContainers", []), *spec["containers"]]}


def script_calls(container) -> list[list[str]]:
    """The ``python -P -m splinelab_course`` calls of a container, as words."""
    if container["command"][:2] == ["sh", "-c"]:
        text = container["args"][0].replace("\\\n", " ")
        lines = [shlex.split(ln) for ln in text.splitlines() if "splinelab_course" in ln]
    else:
        lines = [container["command"]]
    return lines


def test_grading_job_is_an_indexed_job_of_the_course_image(grading_job, values):
    job = grading_job
    assert job["apiVersion"] == "batch/v1" and job["kind"] == "Job"
    spec = job["spec"]
    assert spec["completionMode"] == "Indexed"
    assert spec["completions"] >= 2 and spec["parallelism"] <= spec["completions"]
    pod = spec["template"]["spec"]
    assert pod["restartPolicy"] == "Never"
    assert pod["automountServiceAccountToken"] is False
    assert pod["securityContext"]["seccompProfile"]["type"] == "RuntimeDefault"
    image = values["singleuser"]["image"]
    steps = job_containers(job)
    assert list(steps) == ["course", "collect", "autograde", "release", "publish"]
    assert all(c["image"] == f"{image['name']}:{image['tag']}" for c in steps.values())
    grader = steps["autograde"]
    env = {e["name"]: e["value"] for e in grader["env"]}
    assert int(env["SHARDS"]) == spec["completions"]
    limit = grader["resources"]["limits"]
    assert limit["cpu"] == grader["resources"]["requests"]["cpu"] and limit["memory"]


def test_grading_job_runs_each_step_with_least_privilege(grading_job, values):
    """No step that reads the instructor's files is root; only the grader's sandbox keeps
    root's powers, and it sees neither the instructor's home nor the exchange."""
    steps = job_containers(grading_job)
    mounts = {n: {m["name"]: m for m in c["volumeMounts"]} for n, c in steps.items()}
    for name, c in steps.items():
        ctx = c["securityContext"]
        assert ctx["capabilities"]["drop"] == ["ALL"], name
        root = ctx["runAsUser"] == 0
        if "course" in mounts[name]:  # the instructor's home: their uid, never root
            assert not root and ctx["runAsNonRoot"] is True, name
            assert ctx["runAsUser"] == ctx["runAsGroup"] == instructor_uid(values), name
        if name != "autograde":
            assert ctx["allowPrivilegeEscalation"] is False, name
            assert ctx["readOnlyRootFilesystem"] is True, name
            assert set(ctx["capabilities"].get("add", [])) <= {"DAC_READ_SEARCH"}, name
    assert steps["collect"]["securityContext"]["capabilities"]["add"] == ["DAC_READ_SEARCH"]
    assert mounts["collect"]["nbgrader-exchange"]["readOnly"] is True
    assert set(mounts["autograde"]) == {"scratch"}  # no instructor file, no exchange
    assert mounts["course"]["course"]["readOnly"] is True
    # the sandbox's needs, and nothing on top
    ctx = steps["autograde"]["securityContext"]
    assert set(ctx["capabilities"]["add"]) == {"SYS_ADMIN", "SETUID", "SETGID", "CHOWN",
                                               "DAC_OVERRIDE", "FOWNER", "KILL"}


def test_grading_job_never_runs_the_instructors_configuration(grading_job, docker):
    """The grader (root) loads the image's root-owned nbgrader_config.py, installed over
    whatever the instructor's course holds, and no role configuration."""
    steps = job_containers(grading_job)
    script = steps["autograde"]["args"][0]
    copies = [shlex.split(args) for ins, args in docker if ins == "COPY"]
    [image_config] = [w[-1] for w in copies if w[0] == "exercises/nbgrader_config.py"]
    install = f"install -m 0644 {image_config} /scratch/course/"
    assert install in script
    lines = script.splitlines()
    first_call = next(i for i, ln in enumerate(lines) if "splinelab_course" in ln)
    assert lines.index(next(ln for ln in lines if install in ln)) < first_call
    copied = re.search(r"for d in ([\w ]+); do", steps["course"]["args"][0]).group(1).split()
    assert "nbgrader_config.py" not in copied and "gradebook.db" not in copied
    assert set(copied) == {"src", "source", "release"}
    env = {e["name"]: e["value"] for e in steps["autograde"]["env"]}
    assert not env["JUPYTER_CONFIG_PATH"].startswith("/etc/splinelab")
    assert "cp -rL" in steps["course"]["args"][0]  # links resolved as the instructor


def test_grading_job_collects_with_the_hubs_collector(grading_job):
    """The Job's collect and release steps are the one-machine hub's: the same functions."""
    import ast

    from splinelab_course.hub import commands

    steps = job_containers(grading_job)
    [collect] = script_calls(steps["collect"])
    [release] = script_calls(steps["release"])
    for words, command in ((collect, "collect"), (release, "release-feedback")):
        assert words[:6] == ["python", "-P", "-m", "splinelab_course", "hub", command]
    opts = dict(zip(collect[6::2], collect[7::2]))
    roster = opts["--roster"]
    vols = {v["name"]: v for v in grading_job["spec"]["template"]["spec"]["volumes"]}
    assert vols["roster"]["configMap"]["name"] == "splinelab-roster"
    assert {m["mountPath"] for m in steps["collect"]["volumeMounts"]} >= {
        str(Path(roster).parent), opts["--exchange"]}
    # one collector: the hub's grade and the Job's command both call exchange.collect_course
    for module in ("grade", "commands"):
        src = (REPO / "splinelab_course" / "hub" / f"{module}.py").read_text()
        calls = {ast.unparse(n.func) for n in ast.walk(ast.parse(src))
                 if isinstance(n, ast.Call)}
        assert "exchange.collect_course" in calls, module
    assert commands.main.__module__ == "splinelab_course.hub.commands"


def test_grading_job_shards_grades_and_publishes_as_the_instructor(grading_job, docker):
    steps = job_containers(grading_job)
    calls = script_calls(steps["autograde"])
    assert [w[:4] for w in calls] == [["python", "-P", "-m", "splinelab_course"]] * 3
    assert [w[4] for w in calls] == ["shard", "autograde", "feedback"], calls
    shard, autograde, feedback = calls
    opts = dict(zip(shard[5::2], shard[6::2]))
    assert opts["--index"] == "$k" and 'k="${JOB_COMPLETION_INDEX}"' in steps["autograde"][
        "args"][0]
    assert opts["--course"] == "/scratch/course"
    # graded in the sandbox (no --no-isolation), the shard as its own course
    assert autograde[5:] == ["--course", opts["--into"]] == feedback[5:]
    release = script_calls(steps["release"])[0]
    assert dict(zip(release[6::2], release[7::2]))["--course"] == opts["--into"]
    # the image installs the course package (not a hand-kept list of files)
    copies = [shlex.split(args) for ins, args in docker if ins == "COPY"]
    assert ["splinelab_course", "/tmp/splinelab/splinelab_course"] in copies
    # the shard's output lands in the course, where merge reads it, written by the instructor
    course = {m["name"]: m for m in steps["publish"]["volumeMounts"]}["course"]["mountPath"]
    assert f"{course}/shards/shard-${{JOB_COMPLETION_INDEX}}" in steps["publish"]["args"][0]


def test_formgrader_utils_js_gets_the_hub_links():
    """nbgrader's utils.js, unchanged, with the hub's linkTo after it; the running hub's crawl
    (test_round_trip.py::test_every_formgrader_link_the_instructor_sees_resolves) follows the
    links themselves."""
    from nbgrader.server_extensions.formgrader import handlers

    from splinelab_course.hub import formgrader_links

    theirs = (Path(handlers.static_path) / "js" / "utils.js").read_text()
    assert "var linkTo = function" in theirs and '"/tree/"' in theirs  # what is fixed
    ours = formgrader_links.utils_js().decode()
    assert ours.startswith(theirs) and ours.endswith(formgrader_links.ADDITION)
    # every formgrader page loads it (nbgrader's base template and its grading page)
    for tpl in ("base.tpl", "formgrade/formgrade_macros.html.j2"):
        assert formgrader_links.UTILS in (Path(handlers.template_path) / tpl).read_text()


def test_formgrader_linkto_points_into_jupyterlab(tmp_path):
    """The served utils.js run in node with a stand-in jQuery: a top-level page's notebook
    link goes to the instructor's JupyterLab, path segments encoded."""
    import shutil
    import subprocess

    from splinelab_course.hub import formgrader_links

    node = shutil.which("node")
    assert node, "node is needed (npm installs it, as for the decks)"
    js = tmp_path / "utils.js"
    js.write_bytes(formgrader_links.utils_js())
    run = """
const vm = require('vm'); const ctx = {calls: []}; ctx.window = ctx; ctx.top = ctx;
ctx.base_url = '/user/i/formgrader';  // as the grading page sets it
ctx.document = {currentScript: {src: 'http://h:1/user/i/formgrader/static/js/utils.js?v=1'}};
ctx.$ = x => { if (typeof x === 'function') return;
  const o = {attr: (k, v) => { ctx.calls.push([k, v]); return o; }, 0: 'el'}; return o; };
vm.createContext(ctx); vm.runInContext(require('fs').readFileSync(process.argv[1], 'utf8'), ctx);
vm.runInContext("linkTo('notebook', 'splinelab/autograded/s 1/a.ipynb')(0, 'x')", ctx);
console.log(JSON.stringify(ctx.calls));
"""
    out = subprocess.run([node, "-e", run, str(js)], capture_output=True, text=True,
                         timeout=30, check=True).stdout
    assert json.loads(out) == [["href", "/user/i/lab/tree/splinelab/autograded/s%201/a.ipynb"],
                               ["target", "_blank"]]
