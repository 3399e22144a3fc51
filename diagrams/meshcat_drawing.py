"""What a run draws in Meshcat beyond the station's own visualizers: the
server, the camera on the tool and the surface, and on a plane task the
estimated normal and tangent plane at the tool in the recording."""

import numpy as np
from pydrake.geometry import Box, Cylinder, Meshcat, MeshcatParams, Rgba
from pydrake.math import RigidTransform, RotationMatrix

# The estimate drawn in a recording (draw_plane_estimate): the normal's
# arrow length and radius, the tangent plane's side and thickness (m).
DRAWN_NORMAL = (0.08, 0.002)
DRAWN_PLANE = (0.08, 0.001)


def start_meshcat(host="localhost", port=None):
    """A Meshcat server (on localhost unless asked otherwise)."""
    params = MeshcatParams(host=host)
    if port is not None:
        params.port = port
    return Meshcat(params)


def frame_tool_and_surface(meshcat, station):
    """Point the camera at the probe's tip and the surface beneath it (the
    station's camera_target)."""
    target = np.asarray(station.camera_target, float)
    meshcat.SetCameraPose(target + [0.45, -0.55, 0.25], target)


def draw_plane_estimate(meshcat, logs, R_SW) -> None:
    """Add the estimated normal (a red rod along it from the tool's tip) and
    tangent plane (a translucent blue square through the tip) to the
    Meshcat's recording, at every logged sample of a plane run (its frame
    signals: the estimated normal in world; the tip's state in the
    station's frame, R_SW in world), shown from the first contact on. Call
    after the recording stops and before it is published."""
    length, radius = DRAWN_NORMAL
    side, thickness = DRAWN_PLANE
    normal_path, plane_path = "/drake/plane_estimate/normal", "/drake/plane_estimate/plane"
    meshcat.SetObject(normal_path, Cylinder(radius, length), Rgba(0.85, 0.1, 0.1, 1.0))
    meshcat.SetObject(plane_path, Box(side, side, thickness), Rgba(0.1, 0.4, 0.9, 0.35))
    animation = meshcat.get_mutable_recording()
    touching = np.flatnonzero(np.linalg.norm(np.nan_to_num(logs["measured_force"]), axis=1) > 0)
    first = touching[0] if touching.size else len(logs["time"])
    for path in (normal_path, plane_path):
        animation.SetProperty(animation.frame(0.0), path, "visible", False)
    for k in range(first, len(logs["time"])):
        frame = animation.frame(float(logs["time"][k]))
        n = logs["estimated_normal"][k]
        tip = np.asarray(R_SW).T @ logs["state"][k, :3]
        R = RotationMatrix.MakeFromOneVector(n, 2)
        animation.SetTransform(frame, plane_path, RigidTransform(R, tip))
        animation.SetTransform(frame, normal_path, RigidTransform(R, tip + 0.5 * length * n))
        if k == first:
            for path in (normal_path, plane_path):
                animation.SetProperty(frame, path, "visible", True)
