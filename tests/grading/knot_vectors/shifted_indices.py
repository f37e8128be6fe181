# ruff: noqa
# Takes the control points P_{j-p+1} ... P_{j+1} for span j (one too far right).
# expect-fail: test_segment_table_uniform test_segment_table_repeated
# %% segment_table
def segment_table(knots, order, n_points):
    p = order - 1
    rows = []
    for j in range(p, n_points):
        if knots[j] < knots[j + 1]:
            rows.append((list(range(j - p + 1, j + 2)), (knots[j], knots[j + 1])))
    return rows
