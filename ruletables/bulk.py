"""Making many plain objects at once — a model's tables, its chunks — at full speed.

Python's cycle collector scans every container it tracks again and again while hundreds of
thousands of them are being made, which doubles the time to compile, load or build a large
model. Nothing made in such a burst needs collecting before it ends (tables, syntax trees and
chunks hold no reference cycles), so the collector is paused while they are made and runs
again afterwards.
"""
from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def collector_paused() -> Iterator[None]:
    was_on = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_on:
            gc.enable()
