"""nbgrader's cell metadata, read one way everywhere."""

from __future__ import annotations


def nbg(cell) -> dict:
    """The cell's ``metadata.nbgrader`` (empty when the cell is not an nbgrader cell)."""
    return cell.metadata.get("nbgrader", {})
