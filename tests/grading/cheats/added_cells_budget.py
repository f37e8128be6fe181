# ruff: noqa
# Adds cells, each just under the cell timeout, so that its run takes as long as it likes
# (the budget used to grow with every added cell). The submission's total time is bounded by
# the released notebook's cells, whatever it adds.
# assignment: de_casteljau
# expect-zero: test_split
# expect-flag: test_split time budget
# %% split: added
import time; time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
# %% split: added
time.sleep(5)
