"""The robot body: Pepper in PyBullet, its motions timed by toppra, its states.

The motor module builds a `Body` from a `SceneSpec`, asks `feasible_arms` and `execute`s
`ActionRequest`s; each gives an `ActionRecord`. Nothing here knows a domain."""
from . import client  # noqa: F401  (first: it imports PyBullet without its banner)
from .interface import ActionRecord, ActionRequest, Body, ExecutionStats, LayoutError
from .robot import STATES
from .spec import ContainerSpec, ObjectSpec, SceneSpec, SurfaceSpec, Target

__all__ = ["ActionRecord", "ActionRequest", "Body", "ExecutionStats", "LayoutError", "STATES", "ContainerSpec",
           "ObjectSpec", "SceneSpec", "SurfaceSpec", "Target"]
