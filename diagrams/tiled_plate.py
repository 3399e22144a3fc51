"""A `!PatchedPlate` on the UR10 station: the aluminium plate's top turned
into a layer of compliant tiles (systems/tiled_plate_field.py), and its
truth.

The plate's one collision geometry becomes the first tile (SceneGraph's
ChangeShape) and the others are registered on the same body with copies of
its proximity properties (a body's compliant geometries never meet each
other); each tile's modulus is the base's E_0 = k_0 H / A, the patch's
patch_ratio E_0. A rigid face pressed into them gets one contact surface per
tile it reaches, as SceneGraph computes them (the polygon representation)."""

import numpy as np
from pydrake.geometry import Box, ProximityProperties, RoleAssign
from pydrake.math import RigidTransform

from diagrams.hydroelastic_law import PressLaw, face_side
from systems.tiled_plate_field import TiledPlateField


def add_tiles(plant, scene_graph, plate_body, X_BS: RigidTransform, m, probe,
              press_force: float, approximation: str) -> TiledPlateField:
    """Turn plate_body's compliant box into the tiles of the `!PatchedPlate`
    m (before Finalize), their tops at the surface frame S (X_BS: S in the
    body's frame), pressed with press_force by the probe's face (its only
    collision geometry); the field of the tiles under that face."""
    inspector = scene_graph.model_inspector()
    (gid,) = plant.GetCollisionGeometriesForBody(plate_body)
    box = inspector.GetShape(gid)
    props = inspector.GetProximityProperties(gid)
    # The plate's top in the surface frame's coordinates.
    p_SG = X_BS.inverse() @ inspector.GetPoseInFrame(gid).translation()
    (face,) = plant.GetCollisionGeometriesForBody(probe)
    side = face_side(inspector.GetShape(face))[1]
    hunt_crossley = approximation != "sap"
    field = TiledPlateField(
        stiffness=m.stiffness, layer_thickness=m.layer_thickness, face_side=side,
        press_force=press_force, patch_centre=tuple(m.patch_centre),
        patch_size=tuple(m.patch_size), patch_ratio=m.patch_ratio,
        plate_centre=(float(p_SG[0]), float(p_SG[1])),
        plate_size=(box.width(), box.depth()),
        tau=props.GetPropertyOrDefault("material", "relaxation_time", 0.1),
        hunt_crossley_dissipation=props.GetPropertyOrDefault(
            "material", "hunt_crossley_dissipation", 0.0),
        hunt_crossley=hunt_crossley)
    T = m.layer_thickness
    source = plant.get_source_id()
    for i, (x0, x1, y0, y1, ratio) in enumerate(field.tiles()):
        tile = ProximityProperties(props)
        tile.UpdateProperty("hydroelastic", "hydroelastic_modulus",
                            ratio * field.base_modulus)
        X_BG = X_BS @ RigidTransform([0.5 * (x0 + x1), 0.5 * (y0 + y1), -0.5 * T])
        shape = Box(x1 - x0, y1 - y0, T)
        if i == 0:
            scene_graph.ChangeShape(source, gid, shape, X_BG)
            scene_graph.AssignRole(source, gid, tile, RoleAssign.kReplace)
        else:
            plant.RegisterCollisionGeometry(plate_body, X_BG, shape, f"tile_{i}", tile)
    return field


def tiled_truth(field: TiledPlateField, press_force: float) -> dict:
    """The station's truth (hydroelastic_truth's keys) of the base, far from
    the patch: its k and b at the press, the box law of the layer (the face
    goes through at the depth H, half the layer) and its capacity k_0 H; its
    "tangent" the stiffest tile's k (what the gains before an estimate must
    allow)."""
    law = PressLaw("box", field.base_modulus, field.H, field.face_area, field.face_side,
                   field.H)
    k = field.stiffness
    return {"k": k, "b": field.damping, "capacity": law.capacity(), "law": law,
            "press_depth": press_force / k, "tangent": k * field.patch_ratio
            if field.patch_ratio > 1 else k, "tangent_surface_depth": 0.0}


def plate_axes(R_AW, R_WS) -> np.ndarray:
    """The plate's frame in the station's task frame A (3 x 3, columns its
    x, y and z axes)."""
    return np.asarray(R_AW) @ np.asarray(R_WS)
