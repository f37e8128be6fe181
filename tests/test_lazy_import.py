"""`import splinelab` stays light: surfaces and mesh load on first attribute access; the
numpy-only layers the curves use (geometry, continuity, ops) load with the package."""

import subprocess
import sys

LAZY = ("surfaces", "mesh", "fit")


def run(code: str) -> str:
    return subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                          text=True).stdout.strip()


def test_subpackages_are_not_loaded_by_import_splinelab():
    loaded = run("import sys, splinelab; "
                 f"print(sorted(m for m in {LAZY!r} if 'splinelab.' + m in sys.modules))")
    assert loaded == "[]"


def test_subpackages_load_on_first_use():
    out = run("import splinelab as sl; "
              "print(sl.mesh.cube().n_faces, sl.continuity.junction.__name__, "
              "type(sl.surfaces.sphere()).__name__, sl.ops.trim.__name__, "
              "sl.geometry.frenet.__name__, 'mesh' in dir(sl))")
    assert out == "6 junction FormulaSurface trim frenet True"


def test_unknown_attribute_raises_attribute_error():
    out = run("import splinelab as sl\ntry:\n    sl.nope\nexcept AttributeError as e:\n"
              "    print(e)")
    assert "nope" in out
