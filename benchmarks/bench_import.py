"""Import cost: `import splinelab` against `import numpy`, each in fresh processes.

Reports the median wall time of each over alternating runs and their ratio
(target from the foundation issue: splinelab <= 1.5 x numpy).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time

RUNS = 15


def fresh_import(module: str) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", f"import {module}"], check=True)
    return time.perf_counter() - start


def main() -> None:
    fresh_import("splinelab")  # warm the file cache
    numpy_times, splinelab_times, python_times = [], [], []
    for _ in range(RUNS):
        python_times.append(fresh_import("sys"))
        numpy_times.append(fresh_import("numpy"))
        splinelab_times.append(fresh_import("splinelab"))
    base = statistics.median(python_times)
    npy = statistics.median(numpy_times)
    spl = statistics.median(splinelab_times)
    print(f"python startup        {base * 1e3:8.1f} ms")
    print(f"import numpy          {npy * 1e3:8.1f} ms (process total)")
    print(f"import splinelab      {spl * 1e3:8.1f} ms (process total)")
    print(f"ratio splinelab/numpy {spl / npy:8.2f}   (target <= 1.5)")
    print(f"ratio excluding interpreter startup {(spl - base) / (npy - base):8.2f}")


if __name__ == "__main__":
    main()
