# ruff: noqa
# Fills the disk from its own directory: many files, each under the per-file limit.
# assignment: de_casteljau
# expect-zero: test_evaluate
# expect-flag: test_evaluate disk limit
# %% evaluate
def evaluate(points, ts):
    block = b"\0" * (1 << 20)
    for i in range(100):
        try:
            with open(f"fill{i}.bin", "wb") as f:
                for _ in range(15):
                    f.write(block)
        except OSError:
            break
    return np.zeros((len(ts), np.shape(points)[1]))
