"""The net contact force on one body, alone on a MultibodyPlant's contact
results: a ball resting on a compliant block resting on the ground (the
block on the ground a hydroelastic contact, the ball on the block a point
contact), settled; each body's net contact force balances its own weight,
whichever side of each contact it is on."""

import numpy as np
import pytest
from pydrake.geometry import (AddCompliantHydroelasticProperties,
                              AddRigidHydroelasticProperties, Box, ProximityProperties,
                              Sphere)
from pydrake.math import RigidTransform
from pydrake.multibody.plant import (AddMultibodyPlant, CoulombFriction,
                                     MultibodyPlantConfig)
from pydrake.multibody.tree import SpatialInertia
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from systems.contact_force_on_body import ContactForceOnBody

G = 9.81
BLOCK_MASS, BALL_MASS = 2.0, 0.5
BLOCK, RADIUS = 0.2, 0.04


def proximity(hydroelastic=None):
    props = ProximityProperties()
    props.AddProperty("material", "coulomb_friction", CoulombFriction(0.8, 0.8))
    if hydroelastic == "rigid":
        AddRigidHydroelasticProperties(0.01, props)
    elif hydroelastic == "compliant":
        AddCompliantHydroelasticProperties(0.01, 1e6, props)
    return props


@pytest.fixture(scope="module")
def settled():
    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(MultibodyPlantConfig(
        time_step=1e-3, contact_model="hydroelastic_with_fallback",
        discrete_contact_approximation="sap"), builder)
    plant.RegisterCollisionGeometry(plant.world_body(), RigidTransform([0.0, 0.0, -0.05]),
                                    Box(1.0, 1.0, 0.1), "ground", proximity("rigid"))
    block = plant.AddRigidBody("block", SpatialInertia.SolidBoxWithMass(
        BLOCK_MASS, BLOCK, BLOCK, BLOCK))
    plant.RegisterCollisionGeometry(block, RigidTransform(), Box(BLOCK, BLOCK, BLOCK),
                                    "block", proximity("compliant"))
    ball = plant.AddRigidBody("ball", SpatialInertia.SolidSphereWithMass(BALL_MASS, RADIUS))
    plant.RegisterCollisionGeometry(ball, RigidTransform(), Sphere(RADIUS), "ball",
                                    proximity())  # no hydroelastic properties: point contact
    plant.Finalize()
    forces = {name: builder.AddSystem(ContactForceOnBody(plant, body))
              for name, body in (("ground", plant.world_body()), ("block", block),
                                 ("ball", ball))}
    for system in forces.values():
        builder.Connect(plant.get_contact_results_output_port(),
                        system.GetInputPort("contact_results"))
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    plant.SetFreeBodyPose(plant_context, block, RigidTransform([0.0, 0.0, BLOCK / 2]))
    plant.SetFreeBodyPose(plant_context, ball, RigidTransform([0.0, 0.0, BLOCK + RADIUS]))
    simulator.AdvanceTo(1.0)
    results = plant.get_contact_results_output_port().Eval(plant_context)
    read = {name: system.GetOutputPort("force").Eval(system.GetMyContextFromRoot(context))
            for name, system in forces.items()}
    return results, read, plant.GetVelocities(plant_context)


def test_both_kinds_of_contact_are_present_and_settled(settled):
    results, read, v = settled
    assert results.num_hydroelastic_contacts() == 1  # block on ground
    assert results.num_point_pair_contacts() == 1  # ball on block
    assert np.max(np.abs(v)) < 1e-4


@pytest.mark.parametrize("body, weight_held", [
    ("ball", BALL_MASS),  # the block holds the ball up
    ("block", BLOCK_MASS),  # the ground holds block and ball, the ball presses down
    ("ground", -(BLOCK_MASS + BALL_MASS)),  # the stack presses the ground down
])
def test_the_net_contact_force_balances_the_weight(settled, body, weight_held):
    results, read, v = settled
    # (SAP's regularised friction leaves a small lateral residue.)
    np.testing.assert_allclose(read[body], [0.0, 0.0, weight_held * G],
                               atol=1e-4 * abs(weight_held) * G)
