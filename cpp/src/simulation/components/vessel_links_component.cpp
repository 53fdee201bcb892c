#include "floatdock/simulation/components/vessel_links_component.hpp"

namespace floatdock::simulation {

VesselLinksComponent::VesselLinksComponent(const CoupledModel& model, CouplingContext& context)
    : model_(model), context_(context), workspace_(model.vessel_links) {}

void VesselLinksComponent::pattern(PatternBuilder& pattern) const {
  // The bodies' rows couple through ropes, fenders and blocks: dense among them.
  const int end = 13 * context_.layout.bodies;
  pattern.add_block(0, end, 0, end);
}

void VesselLinksComponent::evaluate(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& /*y*/) {
  loads_ = mooring::evaluate_dock_vessel_links(model_.vessel_links, workspace_, c.dock->X_WB,
                                               c.vessel->X_WB);
}

void VesselLinksComponent::loads(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                                 const Eigen::Ref<const Eigen::VectorXd>& /*yp*/) {
  c.add_to_dock(loads_.F_Do_W);
  c.add_to_vessel(loads_.F_So_W);
}

void VesselLinksComponent::declare_outputs(OutputCatalog& catalog) {
  out_rope_ = catalog.vector("rope_tension", "rope",
                             static_cast<int>(model_.vessel_links.ropes.size()), "N",
                             "tension of the dock-vessel rope");
  out_fender_ = catalog.vector("fender_force", "fender",
                               static_cast<int>(model_.vessel_links.fenders.size()), "N",
                               "compression force of the fender");
}

void VesselLinksComponent::outputs(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                                   const Eigen::Ref<const Eigen::VectorXd>& /*yp*/,
                                   OutputFrame& frame) {
  for (std::size_t i = 0; i < workspace_.rope_tension.size(); ++i) {
    frame[out_rope_ + static_cast<Eigen::Index>(i)] = workspace_.rope_tension[i];
  }
  for (std::size_t i = 0; i < workspace_.fender_force.size(); ++i) {
    frame[out_fender_ + static_cast<Eigen::Index>(i)] = workspace_.fender_force[i];
  }
}

}  // namespace floatdock::simulation
