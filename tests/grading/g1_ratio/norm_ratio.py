# ruff: noqa
# Ratio of the lengths |u| / |v|: ignores direction (accepts corners and cusps).
# expect-fail: test_tangent_ratio test_is_g1 test_retiming_factor
# %% tangent_ratio
def tangent_ratio(u, v, tol=1e-9):
    nu, nv = np.linalg.norm(u), np.linalg.norm(v)
    if nu == 0 or nv == 0:
        return None
    return float(nu / nv)
