# ruff: noqa
# Divides the wrong way round: returns k with v = k u.
# expect-fail: test_tangent_ratio test_retiming_factor test_skidmore_k
# %% tangent_ratio
def tangent_ratio(u, v, tol=1e-9):
    u, v = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
    scale = max(1.0, np.linalg.norm(u), np.linalg.norm(v))
    if np.linalg.norm(u) <= tol * scale or np.linalg.norm(v) <= tol * scale:
        return None
    k = float(np.dot(u, v) / np.dot(u, u))
    return k if np.linalg.norm(v - k * u) <= tol * scale else None
