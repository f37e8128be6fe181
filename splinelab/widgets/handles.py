"""Draggable handle sets of an explorer: points stored as their own positions, and tangent
vectors R_j drawn as handles at P + s·R on the points they are anchored at."""

from __future__ import annotations

import numpy as np

from ..plot import segments_to_polyline, set_line_data

__all__ = ["HandleSet", "TangentSet"]


class HandleSet:
    """Draggable points stored as their own positions."""

    def __init__(self, name, values, labels, artist, texts):
        self.name = name
        self.values = values
        self.labels = labels
        self.artist = artist
        self.texts = texts
        self.visible = True

    def positions(self, explorer) -> np.ndarray:
        return self.values

    def set_position(self, explorer, index: int, xy: np.ndarray) -> None:
        self.values[index] = xy

    def refresh(self, explorer) -> None:
        pos = self.positions(explorer)
        set_line_data(self.artist, pos)
        for text, p in zip(self.texts, pos, strict=False):
            text.set_position(p)


class TangentSet(HandleSet):
    """Tangent vectors R_j anchored at points P[anchor][indices[j]]; handle at P + scale·R."""

    def __init__(self, name, values, labels, artist, texts, anchor, indices, scale, stems):
        super().__init__(name, values, labels, artist, texts)
        self.anchor = anchor
        self.indices = indices
        self.scale = scale
        self.stems = stems

    def bases(self, explorer) -> np.ndarray:
        return explorer._sets[self.anchor].values[self.indices]

    def positions(self, explorer) -> np.ndarray:
        return self.bases(explorer) + self.scale * self.values

    def set_position(self, explorer, index, xy):
        self.values[index] = (xy - self.bases(explorer)[index]) / self.scale

    def refresh(self, explorer):
        super().refresh(explorer)
        set_line_data(self.stems, segments_to_polyline(self.bases(explorer),
                                                       self.positions(explorer)))
