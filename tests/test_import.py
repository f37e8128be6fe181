"""`import splinelab` stays light; `import splinelab.symbolic` brings in sympy."""

from __future__ import annotations

import json
import subprocess
import sys

HEAVY = ("sympy", "scipy", "matplotlib", "ipywidgets")


def loaded_after(statement: str) -> list[str]:
    code = (f"import json, sys; {statement}; "
            f"print(json.dumps([m for m in {HEAVY!r} if m in sys.modules]))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=120)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_import_splinelab_loads_no_heavy_modules():
    assert loaded_after("import splinelab") == []


def test_import_symbolic_loads_sympy():
    assert "sympy" in loaded_after("import splinelab.symbolic")


def test_the_probe_can_fail():
    # the same probe sees a heavy module when one is imported, so the first test is meaningful
    assert loaded_after("import splinelab, scipy") == ["scipy"]
