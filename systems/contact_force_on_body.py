"""The net contact force on one body of a MultibodyPlant, from its contact
results: what the environment applies to a tool, without a sensor between."""

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.multibody.plant import ContactResults
from pydrake.systems.framework import LeafSystem


class ContactForceOnBody(LeafSystem):
    """The sum of the contact forces on `body` (world frame, N): each
    hydroelastic contact's force on the body of its geometry M is F_Ac_W's
    translational part (minus it when the body holds geometry N); each point
    contact's force on body B is contact_force() (minus it on body A).

    .. pydrake_system::

        name: ContactForceOnBody
        input_ports:
        - contact_results
        output_ports:
        - force

    contact_results: a MultibodyPlant's ContactResults (abstract). force (3):
    the net contact force on the body, world frame. `body` must belong to
    `plant` (finalized); its collision geometries are read at construction.
    """

    def __init__(self, plant, body):
        super().__init__()
        self._body = body.index()
        self._geometries = set(plant.GetCollisionGeometriesForBody(body))
        self._results = self.DeclareAbstractInputPort(
            "contact_results", AbstractValue.Make(ContactResults()))
        self.DeclareVectorOutputPort("force", 3, self._calc,
                                     prerequisites_of_calc={self.all_input_ports_ticket()})

    def _calc(self, context, output):
        results = self._results.Eval(context)
        total = np.zeros(3)
        for i in range(results.num_hydroelastic_contacts()):
            info = results.hydroelastic_contact_info(i)
            surface = info.contact_surface()
            f = info.F_Ac_W().translational()
            if surface.id_M() in self._geometries:
                total += f
            elif surface.id_N() in self._geometries:
                total -= f
        for i in range(results.num_point_pair_contacts()):
            info = results.point_pair_contact_info(i)
            if info.bodyB_index() == self._body:
                total += info.contact_force()
            elif info.bodyA_index() == self._body:
                total -= info.contact_force()
        output.set_value(total)
