"""The iteration helper the core needs beyond Python 3.9's standard library.

:func:`itertools.pairwise` is Python 3.10+, and QGIS 3.22 (metadata.txt's qgisMinimumVersion) ships
Python 3.9 on Windows, so the core imports :func:`pairwise` from here instead.
"""
from __future__ import annotations

from collections.abc import Iterable, Iterator
from itertools import tee
from typing import TypeVar

T = TypeVar("T")


def pairwise(iterable: Iterable[T]) -> Iterator[tuple[T, T]]:
    """Successive overlapping pairs, as :func:`itertools.pairwise`: ABCD → AB BC CD; none for
    fewer than two items."""
    first, second = tee(iterable)
    next(second, None)
    return zip(first, second)
