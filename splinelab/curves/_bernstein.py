"""Former location of the Bernstein machinery, now `splinelab._bernstein` (shared by the
curves, `basis.bernstein` and the operations); kept so existing imports keep working."""

from .._bernstein import *  # noqa: F403
from .._bernstein import exact_evaluate  # noqa: F401
