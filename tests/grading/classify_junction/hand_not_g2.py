# ruff: noqa
# By hand: sees that b'' is not a multiple of a'' and concludes "not G2".
# expect-fail: test_hand_classification
# %% hand
a_derivs = [(1, 1), (3, 3), (4, 6)]
b_derivs = [(1, 1), (3, 3), (7, 9)]
hand_C = 1
hand_G = 1
