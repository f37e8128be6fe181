"""deploy/kubernetes/Dockerfile's steps, run here without a container engine (``make test-hub``
only).

No Docker engine runs on the test machine and no container registry is reachable, so the base
image cannot be pulled and the image cannot be built. What can be built is its content: this
test replays the Dockerfile into a directory standing in for the image's root, instruction by
instruction (COPY copies from the repository, ARG values are substituted, absolute paths of the
image are moved under that directory), with Debian's Python 3.11 in place of the base image's.
The one ``pip install`` runs as ``uv pip install`` of the same requirement (the same resolution
from PyPI, minutes faster); steps that change the machine itself (useradd, /etc/passwd) are left
out. Then the result must hold what the image promises: splinelab and every module the lessons
import, JupyterLab's widget and ipympl extensions, nbgrader's assignment list,
jupyterhub-singleuser, the role configuration, the lessons, and the grader of the autograde Job.
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(HERE))
from test_deploy_files import DEPLOY, dockerfile_instructions  # noqa: E402

pytestmark = pytest.mark.hub_only
IMAGE_PATHS = ("/tmp/", "/etc/splinelab", "/opt/splinelab", "/usr/local/bin/", "/home/")
MACHINE_STEPS = ("useradd", "chgrp")
IMAGE_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}  # nothing of the checkout


def lesson_imports() -> set[str]:
    mods = set()
    for src in (REPO / "lessons" / "src").glob("[0-9][0-9]_*.py"):
        for m in re.finditer(r"^\s*(?:from|import) ([a-zA-Z_][\w.]*)", src.read_text(), re.M):
            mods.add(m.group(1))
    return mods


@pytest.fixture(scope="module")
def image(tmp_path_factory):
    uv = os.environ.get("SPLINELAB_HUB_UV") or shutil.which("uv")
    if not uv or not Path(uv).exists():
        pytest.fail("uv is missing: make hub-env installs it (SPLINELAB_HUB_UV)")
    root = tmp_path_factory.mktemp("image")
    venv = root / "venv"
    subprocess.run([uv, "venv", "-q", "--python", "/usr/bin/python3", str(venv)], check=True)
    args = {}
    steps = []

    def inside(word: str) -> str:
        for name, value in args.items():
            word = word.replace(f"${{{name}}}", value).replace(f"${name}", value)
        return (str(root) + word) if word.startswith(IMAGE_PATHS) else word

    for ins, rest in dockerfile_instructions(DEPLOY / "Dockerfile"):
        if ins == "ARG":
            name, _, value = rest.partition("=")
            args[name] = value
        elif ins == "COPY":
            *sources, dest = shlex.split(rest)
            rest, dest = dest, Path(inside(dest))
            for src in sources:
                for path in sorted(REPO.glob(src)):
                    if path.is_dir():  # Docker copies a directory's contents to dest
                        shutil.copytree(path, dest, dirs_exist_ok=True)
                        continue
                    target = dest / path.name if rest.endswith("/") else dest
                    target.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copy2(path, target)
        elif ins == "RUN":
            for command in rest.split("&&"):
                words = [inside(w) for w in shlex.split(command)]
                if words[0] in MACHINE_STEPS or words[-1] == "/etc/passwd":
                    continue
                if words[:2] == ["pip", "install"]:
                    words = [uv, "pip", "install", "-q", "--python", str(venv / "bin" / "python"),
                             *words[2:]]
                elif words[0] in ("python", "splinelab-course"):
                    words[0] = str(venv / "bin" / words[0])
                steps.append(words)
                res = subprocess.run(words, capture_output=True, text=True, timeout=900,
                                     cwd=root, env=IMAGE_ENV)
                assert res.returncode == 0, f"{words}:\n{res.stdout}\n{res.stderr}"
    return {"root": root, "venv": venv, "steps": steps}


def run_in(image, *cmd: str) -> str:
    res = subprocess.run([str(image["venv"] / "bin" / cmd[0]), *cmd[1:]], capture_output=True,
                         text=True, timeout=300, cwd=image["root"], env=IMAGE_ENV)
    assert res.returncode == 0, f"{cmd}:\n{res.stdout}\n{res.stderr}"
    return res.stdout + res.stderr


def test_the_pinned_set_installs_and_every_lesson_import_works(image):
    mods = sorted(m for m in lesson_imports() if not m.startswith("__"))
    assert "splinelab" in mods and "ipywidgets" in {m.split(".")[0] for m in mods}
    code = "import importlib\nfor m in %r:\n    importlib.import_module(m)\n" % mods
    run_in(image, "python", "-c", code)
    where = run_in(image, "python", "-c", "import splinelab; print(splinelab.__file__)")
    assert str(image["venv"]) in where, "splinelab must come from the image, not the checkout"


def test_singleuser_pieces_are_there(image):
    run_in(image, "jupyterhub-singleuser", "--version")
    exts = run_in(image, "jupyter", "labextension", "list")
    for ext in ("jupyter-matplotlib", "@jupyter-widgets/jupyterlab-manager", "@jupyter/nbgrader",
                "anywidget"):
        assert re.search(rf"{re.escape(ext)} v\S+ .*enabled.*OK", exts), (ext, exts)


def test_role_configuration_lessons_and_grader_are_in_place(image):
    root = image["root"]
    for role in ("student", "instructor"):
        assert (root / "etc" / "splinelab" / role / "nbgrader_config.py").exists()
    assert (root / "etc" / "splinelab" / "jupyter_server_common.py").exists()
    lessons = sorted((root / "opt" / "splinelab" / "lessons").glob("*.ipynb"))
    assert len(lessons) == len(list((REPO / "lessons" / "src").glob("[0-9][0-9]_*.py")))
    assert not (root / "tmp" / "splinelab").exists(), "the build copy must be removed"
    out = run_in(image, "python", "-m", "splinelab_course", "autograde",
                 "--help")
    assert "merge" in out and "shard" in out
