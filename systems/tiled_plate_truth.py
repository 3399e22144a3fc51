"""The truth under the probe on a plate of compliant tiles
(systems/tiled_plate_field.py): k and b at the probe face's centre and that
centre's plate coordinates, from the plant's body poses."""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import LeafSystem

from systems.tiled_plate_field import TiledPlateField


class TiledPlateTruth(LeafSystem):
    """k(s) and b(s) of a TiledPlateField at the probe face's centre s, its
    plate coordinates (m along the surface frame's x and y from the surface
    point).

    .. pydrake_system::

        name: TiledPlateTruth
        input_ports:
        - body_poses
        output_ports:
        - stiffness_truth
        - damping_truth
        - surface_position_2d

    body_poses: the plant's (std::vector<RigidTransform>). The face's centre
    is p_BF on the body of index `body_index`; X_WS is the plate's surface
    frame in world. stiffness_truth (1), damping_truth (1): the field's k
    and b there (at the press F_d, the field's press_force);
    surface_position_2d (2): s. The outputs are direct functions of the
    poses (computed when evaluated; the three share the last pose's)."""

    def __init__(self, field: TiledPlateField, body_index: int, p_BF, X_WS: RigidTransform):
        super().__init__()
        self.field, self.body_index = field, int(body_index)
        self.p_BF = np.asarray(p_BF, float)
        self.X_SW = X_WS.inverse()
        self._poses = self.DeclareAbstractInputPort(
            "body_poses", AbstractValue.Make([RigidTransform()]))
        self._last = (None, None)
        for name, sl in (("stiffness_truth", slice(0, 1)), ("damping_truth", slice(1, 2)),
                         ("surface_position_2d", slice(2, 4))):
            self.DeclareVectorOutputPort(
                name, sl.stop - sl.start,
                lambda c, o, sl=sl: o.set_value(self.truth(c)[sl]),
                {self.input_port_ticket(self._poses.get_index())})

    def plate_position(self, X_WB: RigidTransform) -> np.ndarray:
        """The face centre's plate coordinates s (2) with the body at X_WB."""
        return (self.X_SW @ (X_WB @ self.p_BF))[:2]

    def truth(self, context) -> np.ndarray:
        """[k, b, s_x, s_y] at the context's poses (the last one's kept: the
        three outputs of a sample share it)."""
        X_WB = self._poses.Eval(context)[self.body_index]
        key = X_WB.GetAsMatrix34().tobytes()
        if self._last[0] != key:
            s = self.plate_position(X_WB)
            k, b = self.field.at(s.reshape(2, 1))
            self._last = (key, np.array([k[0], b[0], s[0], s[1]]))
        return self._last[1]
