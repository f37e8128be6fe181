# ruff: noqa
# Builds the second half by the mirror y -> -y instead of the half-turn: the same point set,
# but the seams do not line up row for row and the patch is reflected (normals flip).
# expect-fail: test_cylinder_other_half
# %% cylinder
def cylinder_half(r, h):
    k = 4.0 / 3.0
    ring = np.array([[r, 0.0], [r, k * r], [-r, k * r], [-r, 0.0]])
    net = np.empty((4, 4, 3))
    net[..., :2] = ring[:, None, :]
    net[..., 2] = np.linspace(0.0, h, 4)[None, :]
    return net


def other_half(net):
    out = np.array(net, dtype=float)
    out[..., 1] *= -1.0
    return out
