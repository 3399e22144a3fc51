// The net contact force on one body from a MultibodyPlant's contact
// results, as a C++ LeafSystem. Its reference is
// systems/contact_force_on_body.py's ContactForceOnBody: the same ports and
// the same sum, in the same order.
#pragma once

#include <set>
#include <vector>

#include "drake/multibody/plant/contact_results.h"
#include "drake/systems/framework/leaf_system.h"

namespace impedance {

class ContactForceOnBody final : public drake::systems::LeafSystem<double> {
 public:
  // body: the body's index; geometries: its collision geometries.
  ContactForceOnBody(int body, const std::vector<drake::geometry::GeometryId>& geometries)
      : body_(body), geometries_(geometries.begin(), geometries.end()) {
    results_ = &this->DeclareAbstractInputPort(
        "contact_results", drake::Value<drake::multibody::ContactResults<double>>());
    this->DeclareVectorOutputPort("force", 3, &ContactForceOnBody::Calc,
                                  {this->all_input_ports_ticket()});
  }

 private:
  // Each hydroelastic contact's F_Ac_W on the body of its geometry M (minus
  // it on N's), then each point contact's force on body B (minus it on A's).
  void Calc(const drake::systems::Context<double>& context,
            drake::systems::BasicVector<double>* output) const {
    const auto& results =
        results_->Eval<drake::multibody::ContactResults<double>>(context);
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (int i = 0; i < results.num_hydroelastic_contacts(); ++i) {
      const auto& info = results.hydroelastic_contact_info(i);
      const Eigen::Vector3d f = info.F_Ac_W().translational();
      if (geometries_.contains(info.contact_surface().id_M())) {
        total += f;
      } else if (geometries_.contains(info.contact_surface().id_N())) {
        total -= f;
      }
    }
    for (int i = 0; i < results.num_point_pair_contacts(); ++i) {
      const auto& info = results.point_pair_contact_info(i);
      if (info.bodyB_index() == body_) {
        total += info.contact_force();
      } else if (info.bodyA_index() == body_) {
        total -= info.contact_force();
      }
    }
    output->SetFromVector(total);
  }

  const drake::multibody::BodyIndex body_;
  const std::set<drake::geometry::GeometryId> geometries_;
  const drake::systems::InputPort<double>* results_{};
};

}  // namespace impedance
