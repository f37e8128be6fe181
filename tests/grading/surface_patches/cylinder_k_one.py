# ruff: noqa
# Puts the inner arc control points at height r (k = 1): the arc's middle falls inside the
# circle (y(1/2) = 3r/4). Corners and the half-turn are right.
# expect-fail: test_cylinder_midpoint
# %% cylinder
def cylinder_half(r, h):
    ring = np.array([[r, 0.0], [r, r], [-r, r], [-r, 0.0]])
    net = np.empty((4, 4, 3))
    net[..., :2] = ring[:, None, :]
    net[..., 2] = np.linspace(0.0, h, 4)[None, :]
    return net


def other_half(net):
    out = np.array(net, dtype=float)
    out[..., :2] *= -1.0
    return out
