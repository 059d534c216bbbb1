"""The ACT-R engine: clock, buffers, chunks and the goal, imaginal, declarative and procedural
modules; `runtime.engine.model.Model` runs compiled rule tables."""

# The perceptual-motor modules register themselves on import; importing them here gives every
# model built with the default module set its aural, vocal, motor, visual-location, visual and manual
# buffers (the device module before the manual module, which defines its devices there).
from runtime.engine import audio, motor, speech, vision  # noqa: E402,F401
from runtime.engine import devices, manual  # noqa: E402,F401
from runtime.engine import agi  # noqa: E402,F401  (experiment windows, on the devices and vision)
