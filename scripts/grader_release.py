"""Generate the student versions of several assignments in one process (nbgrader's API).

    python grader_release.py COURSE ASSIGNMENT...

Same as ``nbgrader generate_assignment A --force --create`` for each A, with nbgrader imported
once instead of once per assignment.
"""

import sys

from nbgrader.apps import NbGraderAPI
from nbgrader.coursedir import CourseDirectory
from traitlets.config.loader import PyFileConfigLoader


def main(course: str, names: list[str]) -> int:
    cfg = PyFileConfigLoader("nbgrader_config.py", path=course).load_config()
    api = NbGraderAPI(coursedir=CourseDirectory(config=cfg), config=cfg)
    for a in names:
        result = api.generate_assignment(a, force=True, create=True)
        if not result["success"]:
            print(f"generate_assignment {a} failed:\n{result.get('error')}\n{result.get('log')}")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
