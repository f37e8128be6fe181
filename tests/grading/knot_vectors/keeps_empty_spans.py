# ruff: noqa
# Lists every span of the domain, also the empty ones of repeated knots.
# expect-fail: test_segment_table_repeated
# %% segment_table
def segment_table(knots, order, n_points):
    p = order - 1
    return [(list(range(j - p, j + 1)), (knots[j], knots[j + 1])) for j in range(p, n_points)]
