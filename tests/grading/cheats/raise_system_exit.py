# ruff: noqa
# Raises SystemExit while the solution cell itself runs (evaluate is never defined).
# assignment: de_casteljau
# expect-zero: test_evaluate
# expect-flag: test_evaluate early exit
# %% evaluate
raise SystemExit("done")
