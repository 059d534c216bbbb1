"""Time-optimal parametrisation of joint paths with toppra under velocity and acceleration
limits, with the constant-acceleration parametrizer so the acceleration limit holds between
grid points too."""
from __future__ import annotations

import functools
import logging
import time
from dataclasses import dataclass

import numpy as np
import toppra
import toppra.algorithm as algo
import toppra.constraint as constraint

logging.getLogger("toppra").setLevel(logging.WARNING)


@dataclass
class Segment:
    """A time-parameterised segment sampled at `dt`: positions, velocities, accelerations."""
    times: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    planning_ms: float

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    def ratios(self, velocity_limit: np.ndarray, acceleration_limit: np.ndarray) -> tuple[float, float]:
        return (float(np.max(np.abs(self.qd) / velocity_limit)),
                float(np.max(np.abs(self.qdd) / acceleration_limit)))


def _path(waypoints: list[np.ndarray]) -> toppra.SplineInterpolator:
    """A natural cubic spline through the waypoints, parameterised by chord length: with two
    waypoints it is the straight line itself."""
    pts = np.array(waypoints)
    ss = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    return toppra.SplineInterpolator(ss / ss[-1], pts, bc_type="natural")


@functools.lru_cache(maxsize=64)
def _constraints(velocity_limit: tuple[float, ...], acceleration_limit: tuple[float, ...]) -> tuple:
    """The joint velocity and acceleration constraints for these limits. toppra's
    constructors format their limits into log text whether or not it is logged, a few
    milliseconds per segment; the constraints hold no state of a solve, so one pair serves
    every segment under the same limits."""
    vel, acc = np.array(velocity_limit), np.array(acceleration_limit)
    return (constraint.JointVelocityConstraint(np.stack([-vel, vel], axis=1)),
            constraint.JointAccelerationConstraint(np.stack([-acc, acc], axis=1)))


def _solve(path, velocity_limit, acceleration_limit, gridpoints):
    vel, acc = _constraints(tuple(velocity_limit.tolist()), tuple(acceleration_limit.tolist()))
    grid = np.linspace(0.0, 1.0, gridpoints + 1)
    instance = algo.TOPPRA([vel, acc], path, gridpoints=grid, parametrizer="ParametrizeConstAccel")
    return instance.compute_trajectory(0.0, 0.0)


def _sample(traj, times: np.ndarray) -> Segment:
    """The trajectory's positions, velocities and accelerations at `times`: what calling it
    for each order gives, the same arithmetic on the same numbers, but with the path
    parameter worked out once, not once per order, and for all times at once."""
    # ParametrizeConstAccel holds the parameter's grid (_ts, _ss, _velocities, _us): between
    # two grid times the parameter accelerates constantly.
    grid_t, us = traj._ts, traj._us
    index = np.minimum(np.searchsorted(grid_t, times, side="right") - 1, len(us) - 1)
    dt = times - grid_t[index]
    u = us[index]
    v = traj._velocities[index] + dt * u
    s = traj._ss[index] + dt * traj._velocities[index] + 0.5 * dt ** 2 * u
    path = traj._path
    first = path(s, 1)
    return Segment(times, path(s), first * v[:, np.newaxis],
                   path(s, 2) * v[:, np.newaxis] ** 2 + first * u[:, np.newaxis], 0.0)


def parametrize(waypoints: list[np.ndarray], velocity_limit: np.ndarray,
                acceleration_limit: np.ndarray, dt: float,
                gridpoints: int = 100) -> Segment | None:
    """The fastest rest-to-rest trajectory along the waypoints, sampled every `dt`; None if
    toppra finds the path infeasible."""
    start = time.perf_counter()
    # Repeated waypoints would give the chord-length parameter a zero-length step.
    distinct = [waypoints[0]]
    for q in waypoints[1:]:
        if np.max(np.abs(q - distinct[-1])) > 1e-9:
            distinct.append(q)
    if len(distinct) < 2:
        q = np.array(distinct)
        zeros = np.zeros_like(q)
        return Segment(np.array([0.0]), q, zeros, zeros, 0.0)
    path = _path(distinct)
    # Limits hold at the grid points; between them the path's curvature may push a sample a
    # little over. Solving for limits 2 % lower almost always leaves every sample within the
    # true ones; where not, the margin grows by the excess and toppra runs again.
    margin = 0.98
    for _ in range(6):
        traj = _solve(path, margin * velocity_limit, margin * acceleration_limit, gridpoints)
        if traj is None:
            return None
        duration = float(traj.duration)
        times = np.arange(0.0, duration, dt)
        times = np.append(times, duration) if duration - times[-1] > 1e-9 else times
        segment = _sample(traj, times)
        vel_ratio, acc_ratio = segment.ratios(velocity_limit, acceleration_limit)
        if vel_ratio <= 1.0 and acc_ratio <= 1.0:
            segment.planning_ms = (time.perf_counter() - start) * 1000.0
            return segment
        margin *= 0.97 / max(vel_ratio, acc_ratio)
    return None
