"""Independent numeric references shared by the surface tests."""

STENCILS = {0: [(0, 1.0)], 1: [(-1, -0.5), (1, 0.5)], 2: [(-1, 1.0), (0, -2.0), (1, 1.0)]}


def finite_partial(surface, u, v, du, dv, h=1e-4):
    """Central-difference mixed partial d^(du+dv)Q / du^du dv^dv for du, dv <= 2."""
    out = 0
    for a, wa in STENCILS[du]:
        for b, wb in STENCILS[dv]:
            out = out + wa * wb * surface(u + a * h, v + b * h)
    return out / h ** (du + dv)
