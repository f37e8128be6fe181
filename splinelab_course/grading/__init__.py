"""The nbgrader course's grader: exercise sources built and released, every submission run in
the sandbox (``sandbox/``), its answers judged by the instructor's tests in a separate clean
process (``judge``), scores recorded in the gradebook and grades.csv, feedback pages written,
and large classes graded in shards (``shards``). ``commands`` is the command line."""
