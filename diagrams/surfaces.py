"""The surfaces' geometry a scenario states: the point mass's tilted plane
(a `!TiltedPlane` environment, and the k and b over a `!PatchedPlane`) and
the UR10's surface pose (a `!SurfaceModel`'s rpy_deg), as the stations, the
tasks and the validation read them."""

import math

import numpy as np
from pydrake.math import RollPitchYaw, RotationMatrix

from systems.stiffness_field import StiffnessField
from systems.tilted_plane_plant import plane_normal, plane_rotation


def plane_tilt(t) -> float:
    """The tilted plane's tilt (deg): its normal's angle from world up."""
    n = plane_normal(t.roll, t.pitch, t.yaw)
    return math.degrees(math.acos(min(1.0, max(-1.0, float(n[2])))))


def slides_along_plane(direction, normal) -> bool:
    """Whether a slide direction lies within 60 deg of the plane whose unit
    normal is `normal`."""
    d, n = np.asarray(direction, float), np.asarray(normal, float)
    return bool(np.linalg.norm(d - n * (n @ d)) >= 0.5 * np.linalg.norm(d) > 0)


def plane_truth(t, start) -> dict:
    """The tilted plane's truth (a `!TiltedPlane` environment `t`): k, b (per
    axis, equal), the unit normal (world, out of the plane), and the point
    where the vertical line through `start` meets the plane ("below")."""
    n = plane_normal(t.roll, t.pitch, t.yaw)
    start = np.asarray(start, float)
    below = start + np.array([0.0, 0.0, 1.0]) * (n @ (np.asarray(t.point) - start)) / n[2]
    return {"k": [t.stiffness] * 3, "b": [t.damping] * 3, "normal": n.tolist(),
            "below": below.tolist()}


def surface_normal(environment) -> np.ndarray:
    """The unit normal (world, out of the surface) of a `!TiltedPlane` or of
    a `!SurfaceModel`'s surface frame (its z axis)."""
    if hasattr(environment, "rpy_deg"):
        return surface_rotation(environment).matrix()[:, 2].copy()
    return plane_normal(environment.roll, environment.pitch, environment.yaw)


def surface_rotation(m) -> RotationMatrix:
    """The UR10 surface frame's rotation in world (a `!SurfaceModel`'s rpy_deg)."""
    return RotationMatrix(RollPitchYaw([math.radians(a) for a in m.rpy_deg]))


def surface_tilt(m) -> float:
    """The UR10 surface's tilt (deg): its frame's z axis's angle from world up."""
    z = surface_rotation(m).matrix()[2, 2]
    return math.degrees(math.acos(min(1.0, max(-1.0, float(z)))))


def plane_axes(t) -> np.ndarray:
    """The tilted plane's frame in world (3 x 3, columns x, y, z; z its
    normal): the RollPitchYaw of a `!TiltedPlane` environment `t`."""
    return plane_rotation(t.roll, t.pitch, t.yaw)


def stiffness_field(t) -> StiffnessField:
    """k and b over a `!TiltedPlane` environment `t` (uniform), or a
    `!PatchedPlane`'s patch and bump over its base."""
    if not hasattr(t, "patch_ratio"):
        return StiffnessField(t.stiffness, t.damping)
    return StiffnessField(
        t.stiffness, t.damping, patch_centre=tuple(t.patch_centre),
        patch_size=tuple(t.patch_size), patch_ratio=t.patch_ratio,
        patch_damping_ratio=t.patch_damping_ratio or t.patch_ratio,
        bump_centre=tuple(t.bump_centre), bump_width=t.bump_width, bump_ratio=t.bump_ratio)


def plane_coordinates(t, points) -> np.ndarray:
    """Points (N x 3, world) in the tilted plane's coordinates (N x 2, m
    along its frame's x and y from its point)."""
    return (np.atleast_2d(np.asarray(points, float)) - np.asarray(t.point, float)) \
        @ plane_axes(t)[:, :2]
