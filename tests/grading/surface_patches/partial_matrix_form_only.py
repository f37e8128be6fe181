# ruff: noqa
# Only task 1 is done; the normal and the cylinder keep the released stubs.
# expect-fail: test_normal_flat test_normal_curved test_cylinder_corners test_cylinder_midpoint test_cylinder_other_half
# %% patch_normal: stub
# %% cylinder: stub
