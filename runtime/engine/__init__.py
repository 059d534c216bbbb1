"""The ACT-R engine: clock, buffers, chunks and the goal, imaginal, declarative and procedural
modules; `runtime.engine.model.Model` runs compiled rule tables."""

# The perceptual-motor modules register themselves on import; importing them here gives every
# model built with the default module set its aural, vocal, motor, visual-location and visual buffers.
from runtime.engine import audio, motor, speech, vision  # noqa: E402,F401
