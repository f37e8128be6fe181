# ruff: noqa
# Unfinished: only the degree-0 box is done.
# expect-fail: test_basis_uniform test_basis_repeated test_all_basis test_support
# %% basis: stub
# %% all_basis: stub
# %% support: stub
