"""What a run draws in Meshcat beyond the station's own visualizers: the
server, the camera on the whole station, on a plane task the estimated
normal and tangent plane at the tool in the recording, on a raster the
scanned path coloured by the estimated k, and the replay page with the
run's summary over it."""

import html
import math
import re

import matplotlib
import numpy as np
from pydrake.geometry import (Box, Capsule, Convex, Cylinder, Ellipsoid, Mesh, Meshcat,
                              MeshcatParams, Rgba, Role, Sphere)
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.tree import BodyIndex
from pydrake.perception import BaseField, Fields, PointCloud

from diagrams.results import map_colour_range, map_samples

# The replay's summary panel (replay_overlay): the verdict reason's length
# at most (characters), the verdicts' colours (others: red) and its style
# (smaller in a small window).
REASON_CHARS = 160
VERDICT_COLOURS = {"settled": "#1a7f37", "not_settled": "#9a6700", "overshoot": "#9a6700",
                   "bounced": "#9a6700", "no_contact": "#9a6700", "no_map": "#9a6700",
                   "interrupted": "#57606a"}
OVERLAY_STYLE = """
  #replay-summary {
    position: fixed; bottom: 8px; left: 8px; z-index: 1000; max-width: 300px;
    padding: 7px 9px; border-radius: 6px; background: rgba(255, 255, 255, 0.88);
    box-shadow: 0 1px 4px rgba(0, 0, 0, 0.3); color: #1f2328;
    font: 12px/1.3 sans-serif;
  }
  #replay-summary .scenario { font-weight: bold; font-size: 1.15em; word-break: break-all; }
  #replay-summary .verdict { font-weight: bold; }
  #replay-summary .reason { margin: 1px 0 4px 0; }
  #replay-summary table { border-collapse: collapse; }
  #replay-summary th, #replay-summary td { padding: 0 6px 0 0; text-align: right; }
  #replay-summary th { font-weight: normal; text-align: left; }
  #replay-summary thead th, #replay-summary .unit { color: #59636e; }
  #replay-summary thead th { text-align: right; }
  #replay-summary thead th:first-child, #replay-summary .unit { text-align: left; }
  #replay-summary .note { margin-top: 3px; }
  #replay-summary .scale {
    display: inline-block; width: 60px; height: 0.8em; vertical-align: middle;
  }
  @media (max-width: 800px), (max-height: 600px) {
    #replay-summary { max-width: 235px; padding: 4px 7px; font-size: 10px; }
  }
"""
# The estimate drawn in a recording (draw_plane_estimate): the normal's
# arrow length and radius, the tangent plane's side and thickness (m).
DRAWN_NORMAL = (0.08, 0.002)
DRAWN_PLANE = (0.08, 0.001)
# The scanned path drawn on a raster (draw_scan_map): every how many map
# samples a point, the points' size (m), the scan time a drawn piece covers
# (s; each appears in the recording when its last sample is scanned) and
# the colour map (the stiffness map figure's).
SCAN_POINT_EVERY = 5
SCAN_POINT_SIZE = 0.004
SCAN_PIECE_TIME = 0.5
SCAN_COLOUR_MAP = "viridis"
# The camera on the station (frame_tool_and_surface): its elevation above
# the horizontal and its azimuth from square-on to the station toward the
# robot's base (deg); Meshcat's vertical field of view (deg); the narrowest
# window framed (its width to its height); the share of the field of view
# the station fills; how far its picture moves from the middle toward the
# right of that share (0: centred, 1: against its edge).
CAMERA_ELEVATION_DEG = 22.0
CAMERA_AZIMUTH_DEG = 25.0
MESHCAT_FOV_DEG = 75.0
ASPECT = 4 / 3
FILLED_FOV = 0.8
RIGHT_SHIFT = 1.0


def start_meshcat(host="localhost", port=None):
    """A Meshcat server (on localhost unless asked otherwise)."""
    params = MeshcatParams(host=host)
    if port is not None:
        params.port = port
    return Meshcat(params)


def frame_tool_and_surface(meshcat, station):
    """Point the camera at the whole station: on a station with a plant (the
    UR10), every illustration geometry at its start configuration (the robot
    from its base, the tool and the environment under it), seen from the
    side of the line from the base to the surface, a little above; else the
    station's camera_target (the surface under the start) from close by."""
    target = np.asarray(station.camera_target, float)
    plant = getattr(station, "plant", None)
    if plant is None:
        meshcat.SetCameraPose(target + [0.45, -0.55, 0.25], target)
        return
    points = _illustration_corners(plant, station.scene_graph)
    meshcat.SetCameraPose(*_camera_seeing(points, _view_direction(target)))


def _shape_box(shape):
    """The shape's bounding box in its own frame (centre, size), or None
    (a half space)."""
    if isinstance(shape, Box):
        return np.zeros(3), shape.size()
    if isinstance(shape, Cylinder):
        return np.zeros(3), np.array([2 * shape.radius()] * 2 + [shape.length()])
    if isinstance(shape, Sphere):
        return np.zeros(3), np.full(3, 2 * shape.radius())
    if isinstance(shape, Capsule):
        return np.zeros(3), np.array([2 * shape.radius()] * 2
                                     + [shape.length() + 2 * shape.radius()])
    if isinstance(shape, Ellipsoid):
        return np.zeros(3), 2 * np.array([shape.a(), shape.b(), shape.c()])
    if isinstance(shape, (Mesh, Convex)):
        return shape.GetConvexHull().CalcBoundingBox()
    return None


def _illustration_corners(plant, scene_graph) -> np.ndarray:
    """The world corners (rows) of the bounding boxes of every body's
    illustration geometries in the plant's default configuration."""
    context = plant.CreateDefaultContext()
    inspector = scene_graph.model_inspector()
    signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)]) / 2
    corners = []
    for index in range(plant.num_bodies()):
        body = plant.get_body(BodyIndex(index))
        X_WB = plant.EvalBodyPoseInWorld(context, body)
        corners.append(X_WB.translation()[None, :])
        for geometry in inspector.GetGeometries(plant.GetBodyFrameIdOrThrow(body.index()),
                                                Role.kIllustration):
            box = _shape_box(inspector.GetShape(geometry))
            if box is None:
                continue
            X_WG = X_WB @ inspector.GetPoseInFrame(geometry)
            centre, size = box
            corners.append((X_WG.multiply((centre + signs * size).T)).T)
    return np.vstack(corners)


def _view_direction(target) -> np.ndarray:
    """The unit direction from the station to the camera: square-on to the
    horizontal line from the robot's base (the world origin) to `target`,
    on the side toward world -y, turned CAMERA_AZIMUTH_DEG toward the base
    and raised CAMERA_ELEVATION_DEG."""
    along = np.array([target[0], target[1], 0.0])
    along = along / np.linalg.norm(along) if np.linalg.norm(along) > 1e-9 else \
        np.array([-1.0, 0.0, 0.0])
    side = np.cross([0.0, 0.0, 1.0], along)
    if side[1] > 0:
        side = -side
    azimuth, elevation = np.radians([CAMERA_AZIMUTH_DEG, CAMERA_ELEVATION_DEG])
    horizontal = np.cos(azimuth) * side - np.sin(azimuth) * along
    return np.cos(elevation) * horizontal + [0.0, 0.0, np.sin(elevation)]


def _camera_seeing(points, direction):
    """(camera position, target) in world: the camera along the unit
    `direction` from the target, looking at it, as near as keeps every point
    within FILLED_FOV of Meshcat's field of view in a window of ASPECT or
    wider, the points' picture centred in height and moved RIGHT_SHIFT of
    the way from the middle to the right of that field (the replay's panel
    is on the left, replay_overlay)."""
    forward = -np.asarray(direction, float)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    tan_up = np.tan(np.radians(FILLED_FOV * MESHCAT_FOV_DEG / 2))
    tan_right = ASPECT * tan_up
    target = 0.5 * (points.min(axis=0) + points.max(axis=0))
    for _ in range(4):
        q = points - target
        distance = np.max(np.maximum(np.abs(q @ right) / tan_right, np.abs(q @ up) / tan_up)
                          - q @ forward)
        depth = q @ forward + distance
        x, y = (q @ right) / depth, (q @ up) / depth
        target = target + distance * (0.5 * (x.max() + x.min()) * right
                                      + 0.5 * (y.max() + y.min()) * up)
    slack = tan_right - 0.5 * (x.max() - x.min())
    target = target - RIGHT_SHIFT * slack * distance * right
    return target - distance * forward, target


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


def scan_colours(k, k_range) -> np.ndarray:
    """The colours (3 x N, uint8 RGB) of estimates `k` on SCAN_COLOUR_MAP
    over k_range = [low, high] (N/m), clipped to its ends."""
    low, high = k_range
    span = high - low if high > low else 1.0  # (a range of one value: its colour)
    t = np.clip((np.asarray(k, float) - low) / span, 0.0, 1.0)
    rgba = matplotlib.colormaps[SCAN_COLOUR_MAP](t)
    return np.round(255.0 * rgba[:, :3]).astype(np.uint8).T


def draw_scan_map(meshcat, logs, path, R_SW) -> list[float] | None:
    """Add a raster's map to the Meshcat's recording: the tool's positions
    on the raster's lines with an estimate (diagrams.results.map_samples,
    every SCAN_POINT_EVERY-th), as points coloured by the estimated k
    (scan_colours over map_colour_range, summary.json's
    stiffness_map.colour_range_n_m), in pieces of SCAN_PIECE_TIME of scan,
    each shown from the time its last sample was scanned, so that the map
    grows behind the tool. `path` is the raster's waypoints, R_SW the
    station's frame (its states' frame) in world. Returns the colours'
    k range, None when no sample is on a line. Call after the recording
    stops and before it is published."""
    rows = np.flatnonzero(map_samples(path, logs))
    if rows.size == 0:
        return None
    k = logs["task_stiffness"][:, 0]
    k_range = map_colour_range(k[rows])
    rows = rows[::SCAN_POINT_EVERY]
    time = logs["time"][rows]
    points = (np.asarray(logs["state"])[rows, :3] @ np.asarray(R_SW)).T  # R_SW' p, column-wise
    colours = scan_colours(k[rows], k_range)
    animation = meshcat.get_mutable_recording()
    pieces = np.floor((time - time[0]) / SCAN_PIECE_TIME).astype(int)
    for piece in np.unique(pieces):
        take = np.flatnonzero(pieces == piece)
        cloud = PointCloud(take.size, Fields(BaseField.kXYZs | BaseField.kRGBs))
        cloud.mutable_xyzs()[:] = points[:, take]
        cloud.mutable_rgbs()[:] = colours[:, take]
        name = f"/drake/stiffness_map/piece_{piece:04d}"
        meshcat.SetObject(name, cloud, point_size=SCAN_POINT_SIZE)
        animation.SetProperty(animation.frame(0.0), name, "visible", False)
        animation.SetProperty(animation.frame(float(time[take[-1]])), name, "visible", True)
    return k_range


def replay_html(meshcat, summary: dict) -> str:
    """The Meshcat's StaticHtml page (its recording) with the run's summary
    (diagrams.results.summarize) over it in a fixed panel
    (replay_overlay)."""
    return with_overlay(meshcat.StaticHtml(), replay_overlay(summary))


def with_overlay(page: str, overlay: str) -> str:
    """The HTML `page` with `overlay` inserted at the end of its body.
    Raises ValueError when the page has no </body>."""
    end = page.rfind("</body>")
    if end < 0:
        raise ValueError("replay page: no </body> to put the overlay before")
    return page[:end] + overlay + "\n" + page[end:]


def replay_overlay(summary: dict) -> str:
    """A fixed panel in the page's bottom left corner (HTML: a style and a
    div, every text escaped, no network resources): the scenario's name,
    the verdict and its reason (short_reason; the whole reason as its
    tooltip), the final estimates of k (N/m), b (N s/m) and p_e (mm) beside
    the truth along each of the task's axes, and on a plane task the
    estimated normal's angle to the truth and its standard error (deg), on
    a raster the scale of the path's colours (draw_scan_map)."""
    e = html.escape
    verdict = str(summary.get("verdict", ""))
    reason = str(summary.get("verdict_reason", ""))
    axes = [str(a) for a in summary.get("axes", [])]
    estimate, truth = summary.get("estimate", {}), summary.get("truth", {})
    has = estimate.get("has_estimate", [True] * len(axes))
    rows = []
    for i, axis in enumerate(axes):
        along = "" if len(axes) == 1 else f" ({e(axis)})"
        for key, label, unit, scale, digits in (
                ("k", "k", "N/m", 1.0, ".4g"), ("b", "b", "N s/m", 1.0, ".4g"),
                ("p_e", "p<sub>e</sub>", "mm", 1e3, ".2f")):
            value = _at(estimate.get(key), i) if _at(has, i) else None
            rows.append(f"<tr><th>{label}{along}</th>"
                        f"<td>{e(_number(value, scale, digits))}</td>"
                        f"<td>{e(_number(_at(truth.get(key), i), scale, digits))}</td>"
                        f"<td class=\"unit\">{e(unit)}</td></tr>")
    notes = []
    missing = [axis for i, axis in enumerate(axes) if not _at(has, i)]
    if missing:
        notes.append(f"no estimate along {e(', '.join(missing))}")
    plane = summary.get("tilted_plane")
    if plane and plane.get("contact", True):
        notes.append(f"normal {e(_number(plane.get('normal_error_deg'), digits='.3g'))}&deg; "
                     "from the truth (standard error "
                     f"{e(_number(plane.get('normal_std_deg'), digits='.3g'))}&deg;)")
    elif plane:
        notes.append("normal: no contact")
    k_range = (summary.get("stiffness_map") or {}).get("colour_range_n_m")
    if k_range:
        stops = ", ".join("#{:02x}{:02x}{:02x}".format(*c) for c in
                          scan_colours(np.linspace(*k_range, 5), k_range).T)
        notes.append("path coloured by the estimated k: "
                     f"{e(_number(k_range[0], digits='.3g'))} "
                     f"<span class=\"scale\" style=\"background: linear-gradient(to right, "
                     f"{stops})\"></span> {e(_number(k_range[1], digits='.3g'))} N/m")
    heading = f"along {e(axes[0])}" if len(axes) == 1 else ""
    colour = VERDICT_COLOURS.get(verdict, "#cf222e")
    return (
        f"<style>{OVERLAY_STYLE}</style>\n"
        "<div id=\"replay-summary\">"
        f"<div><span class=\"scenario\">{e(str(summary.get('scenario', '')))}</span> "
        f"<span class=\"verdict\" style=\"color: {colour}\">{e(verdict)}</span></div>"
        f"<div class=\"reason\" title=\"{e(reason)}\">{e(short_reason(reason))}</div>"
        f"<table><thead><tr><th>{heading}</th><th>estimate</th><th>truth</th><th></th></tr>"
        f"</thead><tbody>{''.join(rows)}</tbody></table>"
        + "".join(f"<div class=\"note\">{note}</div>" for note in notes)
        + "</div>")


def short_reason(reason: str, limit: int = REASON_CHARS) -> str:
    """The verdict reason's first clause (up to its first semicolon), at
    most `limit` characters: longer, without its parentheses, and if still
    longer cut at a word (with an ellipsis)."""
    clause = " ".join(reason.split(";", 1)[0].split())
    while len(clause) > limit:
        bare = re.sub(r"\s*\([^()]*\)", "", clause)
        if bare == clause:
            cut = clause[:limit - 1].rsplit(" ", 1)[0].rstrip(",;:")
            return cut + "\u2026"
        clause = bare
    return clause


def _at(values, i):
    """values[i] (None past its end), or values itself when it is not a
    sequence."""
    if isinstance(values, (list, tuple, np.ndarray)):
        return values[i] if i < len(values) else None
    return values


def _number(value, scale=1.0, digits=".4g") -> str:
    """`value` times `scale` in the format `digits` (".4g": 4 significant
    digits), or a dash (None, not finite, not a number)."""
    try:
        number = scale * float(value)
    except (TypeError, ValueError):
        return "\u2013"
    return format(number, digits) if math.isfinite(number) else "\u2013"
