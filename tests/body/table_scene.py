"""The paper's table-setting scene as test data (a DSL domain will provide it later).

The robot stands at the origin facing +x; the main table is in front of it, the diner sits
across it facing the robot, and the basket stands on a side table at the robot's right.
Pepper's arms are short: the place setting and the basket lie where the right arm reaches
the table top with the palm turned down, and the basket holds one object at a time (a
fuller basket leaves the hand no room between the objects).
"""
from __future__ import annotations

import math
from dataclasses import replace

from runtime.body.spec import ContainerSpec, ObjectSpec, SceneSpec, SurfaceSpec, Target

TABLE_HEIGHT = 0.63
UTENSILS = ("plate", "napkin", "fork", "knife", "spoon", "glass")

SURFACES = (
    SurfaceSpec("main-table", center=(0.62, 0.145), size=(0.64, 0.93), height=TABLE_HEIGHT),
    SurfaceSpec("side-table", center=(0.305, -0.44), size=(0.33, 0.18), height=TABLE_HEIGHT,
                colour=(0.50, 0.36, 0.25, 1.0)),
)
CONTAINERS = (ContainerSpec("basket", "side-table", center=(0.305, -0.44), size=(0.32, 0.17),
                            wall_height=0.01),)
# Where the robot picks from: the object to be placed next is put here.
PICK_SLOT = (0.395, -0.43)


def _utensil(name, shape, size, mass, colour):
    return ObjectSpec(name, shape, size, mass, colour, "basket", PICK_SLOT)


# Sponges with the utensils glued on, as in the paper's experiment: light and easy to hold.
OBJECTS = (
    _utensil("plate", "cylinder", (0.055, 0.02), 0.12, (0.95, 0.95, 0.95, 1.0)),
    _utensil("napkin", "box", (0.07, 0.07, 0.02), 0.02, (0.85, 0.20, 0.20, 1.0)),
    _utensil("fork", "box", (0.11, 0.02, 0.02), 0.04, (0.60, 0.60, 0.65, 1.0)),
    _utensil("knife", "box", (0.06, 0.02, 0.02), 0.04, (0.40, 0.40, 0.45, 1.0)),
    _utensil("spoon", "box", (0.10, 0.025, 0.02), 0.04, (0.75, 0.75, 0.30, 1.0)),
    _utensil("glass", "cylinder", (0.028, 0.045), 0.10, (0.30, 0.60, 0.90, 1.0)),
)

# The informal etiquette schema: the plate anchors the setting, the rest are relative.
PLATE_AT = (0.45, -0.20, TABLE_HEIGHT + 0.01)
ETIQUETTE = {
    "plate": Target(pose=PLATE_AT),
    "napkin": Target("on", "plate"),
    "fork": Target("left", "plate"),
    "knife": Target("right", "plate"),
    "spoon": Target("right", "knife"),
    "glass": Target("over", "knife"),
}
# Gaps between the footprints: the fork 9.5 cm from the plate's centre, the glass 6.5 cm
# beyond the knife's, the knife 11 cm from the plate's centre, and 4.5 cm between the knife
# and the spoon for the fingers.
SPACING = {"left": 0.03, "right": 0.045, "over": 0.007, "under": 0.025, "near": 0.035}
# How far each footprint reaches across the diner's view (along y) and along it (x).
ACROSS = {"plate": 0.055, "napkin": 0.035, "fork": 0.01, "knife": 0.01, "spoon": 0.0125, "glass": 0.028}
ALONG = {"plate": 0.055, "knife": 0.03, "spoon": 0.05, "glass": 0.028}
HANDOVER_POINT = (0.42, -0.22, 0.78)

# What must already be on the table for each utensil's etiquette place to exist.
ANCHORS = {"plate": (), "napkin": ("plate",), "fork": ("plate",), "knife": ("plate",),
           "spoon": ("plate", "knife"), "glass": ("plate", "knife")}


def scene_for(utensil: str) -> SceneSpec:
    """The utensil under test in the basket, and the objects its place is relative to."""
    names = set(ANCHORS[utensil]) | {utensil}
    return SceneSpec(
        surfaces=SURFACES, containers=CONTAINERS,
        objects=tuple(o for o in OBJECTS if o.name in names), main_surface="main-table",
        diner_yaw=math.pi, spacing=SPACING,
        layout={n: t for n, t in ETIQUETTE.items() if n in names},
        handover_point=HANDOVER_POINT)


def waiting_scene() -> SceneSpec:
    """All six utensils, waiting in a row at the far left of the main table, out of the
    robot's reach; the basket is empty until one is put in it."""
    objects = tuple(replace(o, start_on="main-table", start=(0.85, 0.10 + 0.09 * k))
                    for k, o in enumerate(OBJECTS))
    return replace(scene_for("plate"), objects=objects, layout=dict(ETIQUETTE))


# Where each utensil waits when all of them are in the basket, apart enough not to touch.
BASKET_SLOTS = {"plate": (0.41, -0.47), "napkin": (0.18, -0.37), "fork": (0.38, -0.37),
                "knife": (0.30, -0.48), "spoon": (0.26, -0.37), "glass": (0.18, -0.45)}


def basket_scene(names=UTENSILS) -> SceneSpec:
    """The utensils named, all waiting in the basket, and the etiquette's layout of them."""
    objects = tuple(replace(o, start_on="basket", start=BASKET_SLOTS[o.name]) for o in OBJECTS
                    if o.name in names)
    return replace(scene_for("plate"), objects=objects,
                   layout={n: t for n, t in ETIQUETTE.items() if n in names})


def mirrored(scene: SceneSpec) -> SceneSpec:
    """The scene reflected left to right (y -> -y), for the other arm. The layout is
    dropped: a reflection swaps the diner's left and right, so targets there are given as
    reflected explicit poses."""
    def flip(xy):
        return (xy[0], -xy[1])

    x, y, z = scene.handover_point
    return replace(
        scene,
        surfaces=tuple(replace(s, center=flip(s.center)) for s in scene.surfaces),
        containers=tuple(replace(c, center=flip(c.center)) for c in scene.containers),
        objects=tuple(replace(o, start=flip(o.start), yaw=-o.yaw) for o in scene.objects),
        layout={}, handover_point=(x, -y, z))
