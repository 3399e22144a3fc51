"""The stations a scenario can name, each a Diagram with named ports that
the loop (diagrams/loop.py) connects to, and the same interface:

  ports    control_force (3, a force command) or velocity_command (3, a
           task-frame speed), its `command`; measured_state (6, [p, p']),
           measured_force (3), contact (1), true_force (3)
  axes, truth, q0, start_tool_position, camera_target, surface_normal,
  R_SW (the station's frame in world), world_down_axes, log_period,
  logged (its signals the loop logs), initialize(root_context),
  add_truth_systems(builder), true_contact_force(logs), true_normals(logs),
  surface_offsets(normals)."""

from diagrams.point_mass_station import PointMassStation
from diagrams.scenario import Ur10
from diagrams.ur10_station import Ur10Station


def make_station(scenario, meshcat=None):
    """The station the scenario's `station` names; with a Meshcat, the UR10
    is shown there (its own visualizers; the point mass has no 3-D model).
    Raises the UR10 station's errors (ReachError, ModelFileError,
    ForceCapacityError)."""
    if isinstance(scenario.station, Ur10):
        return Ur10Station(scenario, meshcat)
    return PointMassStation(scenario)
