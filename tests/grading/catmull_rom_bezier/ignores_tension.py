# ruff: noqa
# Always uses the Catmull-Rom tangent (P_{i+1} - P_{i-1}) / 2, whatever the tension.
# Every test uses some tension other than 1/2; the hull example is unaffected.
# expect-fail: test_cardinal_matrix test_cr_to_bezier test_bezier_points
# %% cardinal_matrix
def cardinal_matrix(tension):
    half = sp.Rational(1, 2)
    A = sp.Matrix.vstack(T.subs(t, 0), T.subs(t, 1), T.diff(t).subs(t, 0), T.diff(t).subs(t, 1))
    S = sp.Matrix([[0, 1, 0, 0], [0, 0, 1, 0], [-half, 0, half, 0], [0, -half, 0, half]])
    return A.inv() * S
# %% bezier_points
def bezier_points(points, tension=0.5):
    p = np.asarray(points, dtype=float)
    p0, p1, p2, p3 = p[:-3], p[1:-2], p[2:-1], p[3:]
    return np.stack([p1, p1 + (p2 - p0) / 6, p2 - (p3 - p1) / 6, p2], axis=1)
