"""The web assets the course ships offline: reveal.js, require.js, MathJax 2 and jQuery from the
npm registry (pinned in package.json / package-lock.json), installed once into node_modules/ and
copied next to the pages that load them (decks, feedback pages); and axe-core, which the
browser tests inject into those pages (installed the same way, never shipped)."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

from .layout import REPO


class AssetError(RuntimeError):
    """An npm asset is missing or has the wrong major version."""


# npm package -> (major version required, files/dirs copied into vendor/<package>/)
NPM_ASSETS = {
    "reveal.js": (4, ["dist", "plugin"]),
    "requirejs": (2, ["require.js"]),
    "jquery": (2, ["dist/jquery.min.js"]),
    # MathJax 2 with the TeX-AMS_CHTML-full,Safe configuration nbconvert uses by default.
    "mathjax": (2, ["MathJax.js", "config/TeX-AMS_CHTML-full.js", "config/Safe.js",
                    "config/local", "extensions", "jax/input/TeX", "jax/element",
                    "jax/output/CommonHTML", "fonts/HTML-CSS/TeX/woff", "localization/en"]),
}
# npm packages the tests use (never copied next to a page): axe-core, the accessibility
# audits of make test-ui (tests/ui/axe_audit.py)
TEST_ASSETS = {"axe-core": (4, ["axe.min.js"])}

def ensure_npm_packages() -> Path:
    """Install the pinned npm packages into REPO/node_modules (npm ci) if any is missing."""
    modules = REPO / "node_modules"

    def installed() -> dict[str, str | None]:
        out = {}
        for name in {**NPM_ASSETS, **TEST_ASSETS}:
            meta = modules / name / "package.json"
            out[name] = json.loads(meta.read_text())["version"] if meta.exists() else None
        return out

    if any(v is None for v in installed().values()):
        npm = shutil.which("npm")
        if npm is None:
            raise AssetError(
                "npm was not found on PATH. The offline decks need reveal.js, require.js, "
                "MathJax 2 and jQuery from the npm registry: install Node.js and npm "
                "(Debian: apt-get install -y npm), then rerun `make slides`.")
        cmd = [npm, "ci" if (REPO / "package-lock.json").exists() else "install",
               "--no-audit", "--no-fund", "--loglevel=error"]
        print("splinelab_course:", " ".join(cmd[1:2]), "(npm packages for the decks)", flush=True)
        proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
        if proc.returncode != 0:
            raise AssetError(f"`{' '.join(cmd)}` failed:\n{proc.stdout}{proc.stderr}")
    for name, version in installed().items():
        major = {**NPM_ASSETS, **TEST_ASSETS}[name][0]
        if version is None or int(version.split(".")[0]) != major:
            raise AssetError(f"npm package {name} is {version}, expected major version {major}; "
                             "delete node_modules/ and rerun")
    return modules


def vendor(out: Path, names: list[str] | None = None) -> None:
    """Copy the npm assets ``names`` (default: all) into out/vendor/ (skipped when the same
    versions are there)."""
    names = list(NPM_ASSETS) if names is None else names
    modules = ensure_npm_packages()
    dest = out / "vendor"
    stamp = dest / "versions.json"
    versions = {n: json.loads((modules / n / "package.json").read_text())["version"]
                for n in names}
    if stamp.exists() and json.loads(stamp.read_text()) == versions:
        return
    shutil.rmtree(dest, ignore_errors=True)
    for name in names:
        _, parts = NPM_ASSETS[name]
        for part in parts:
            src, dst = modules / name / part, dest / name / part
            if src.is_dir():
                shutil.copytree(src, dst)
            elif src.is_file():
                dst.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, dst)
            else:
                raise AssetError(f"npm package {name} has no {part}")
    stamp.write_text(json.dumps(versions, indent=1) + "\n")
