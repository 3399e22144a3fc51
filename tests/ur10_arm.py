"""The UR10 with the flat-probe tool welded to its flange, alone in a
MultibodyPlant (no environment, no servo): the arm the station's systems
are built on, for testing them one at a time."""

import numpy as np
from pydrake.multibody.plant import MultibodyPlant

from models import model_file, offline_parser

# The reference configuration (models/README.md): tool straight down.
Q_DOWN = np.array([0.0, -np.pi / 2, np.pi / 2, -np.pi / 2, -np.pi / 2, 0.0])


def ur10_with_tool(time_step=0.0, builder=None):
    """(plant, arm, tool), finalized (added to `builder` if given); the
    flange welded to the tool's sensor_frame."""
    plant = MultibodyPlant(time_step)
    if builder is not None:
        plant = builder.AddSystem(plant)
    parser = offline_parser(plant)
    arm = parser.AddModels(model_file("ur10"))[0]
    tool = parser.AddModels(model_file("tool"))[0]
    plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm))
    plant.WeldFrames(plant.GetFrameByName("flange", arm),
                     plant.GetFrameByName("sensor_frame", tool))
    plant.Finalize()
    return plant, arm, tool
