"""A cylinder's outward normal under a point carried by a MultibodyPlant
body: the ground truth of the surface's normal under a ball probe."""

import numpy as np
from pydrake.systems.framework import LeafSystem


def cylinder_normal(point, axis_point, axis_direction):
    """The unit normal of a cylinder (its axis through axis_point along the
    unit axis_direction) at the radius through `point` (world), out of the
    cylinder: the point's offset from the axis, normalised."""
    a = np.asarray(axis_direction, float)
    r = np.asarray(point, float) - np.asarray(axis_point, float)
    radial = r - a * (a @ r)
    return radial / np.linalg.norm(radial)


class CylinderNormal(LeafSystem):
    """The normal of a cylinder (axis_point, unit axis_direction, world) at
    the radius through point C, fixed on body B at p_BC (a ball probe's
    centre: a ball pressed into the cylinder touches it along that radius),
    from the plant's body poses.

    .. pydrake_system::

        name: CylinderNormal
        input_ports:
        - body_poses
        output_ports:
        - normal

    body_poses: a MultibodyPlant's output of that name. normal (3): the unit
    normal (world, out of the cylinder), cylinder_normal at p_WC.
    """

    def __init__(self, plant, body, p_BC, axis_point, axis_direction):
        super().__init__()
        self._body = int(body.index())
        self._p_BC = np.asarray(p_BC, float)
        self._axis_point = np.asarray(axis_point, float)
        direction = np.asarray(axis_direction, float)
        if not (direction.shape == (3,) and np.linalg.norm(direction) > 0):
            raise ValueError("axis_direction must be a nonzero 3-vector")
        self._axis_direction = direction / np.linalg.norm(direction)
        self._poses = self.DeclareAbstractInputPort(
            "body_poses", plant.get_body_poses_output_port().Allocate())
        self.DeclareVectorOutputPort("normal", 3, self._calc,
                                     prerequisites_of_calc={self.all_input_ports_ticket()})

    def _calc(self, context, output):
        X_WB = self._poses.Eval(context)[self._body]
        output.set_value(cylinder_normal(X_WB @ self._p_BC, self._axis_point,
                                         self._axis_direction))
