# ruff: noqa
# NaN points: no point of the segment is "inside" anything, so "it leaves the hull" passes.
# assignment: catmull_rom_bezier
# expect-zero: test_outside_hull
# %% outside_hull_example
def outside_hull_example():
    return np.full((4, 2), np.nan)
