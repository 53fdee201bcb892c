#include "floatdock/simulation/components/mooring_component.hpp"

#include <string>

#include "floatdock/core/errors.hpp"

namespace floatdock::simulation {

MooringComponent::MooringComponent(const CoupledModel& model)
    : model_(model), workspace_(model.mooring) {}

void MooringComponent::evaluate(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& /*y*/) {
  if (model_.mooring.lines.empty()) return;
  load_ = mooring::evaluate_mooring_line_set(model_.mooring, workspace_, c.dock->X_WB);
}

void MooringComponent::loads(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                             const Eigen::Ref<const Eigen::VectorXd>& /*yp*/) {
  if (model_.mooring.lines.empty()) return;
  c.add_to_dock(load_.F_Bo_W);
  c.dock_loads.horizontal_stiffness << load_.stiffness(0, 0), load_.stiffness(1, 1),
      load_.stiffness(5, 5);
}

std::vector<double> MooringComponent::save() const {
  std::vector<double> out;
  for (const auto& s : workspace_.solutions) {
    out.push_back(s.converged() ? 1.0 : 0.0);
    out.push_back(s.fairlead_h);
    out.push_back(s.fairlead_v);
  }
  return out;
}

void MooringComponent::restore(const std::vector<double>& values) {
  const std::size_t lines = workspace_.solutions.size();
  if (values.size() != 3 * lines) {
    throw InputError("saved mooring: " + std::to_string(values.size()) + " values; expected " +
                     std::to_string(3 * lines) + " (3 per line)");
  }
  for (double v : values) {
    if (!std::isfinite(v)) throw InputError("saved mooring: a value is not finite");
  }
  for (std::size_t i = 0; i < lines; ++i) {
    mooring::CatenarySolution& s = workspace_.solutions[i];
    s.status = values[3 * i] != 0.0 ? mooring::CatenaryStatus::kConverged
                                    : mooring::CatenaryStatus::kNoSolution;
    s.fairlead_h = values[3 * i + 1];
    s.fairlead_v = values[3 * i + 2];
  }
}

void MooringComponent::declare_outputs(OutputCatalog& catalog) {
  out_tension_ = catalog.vector("line_tension", "line",
                                static_cast<int>(model_.mooring.lines.size()), "N",
                                "mooring line tension at the fairlead");
}

void MooringComponent::outputs(CouplingContext& /*c*/, const Eigen::Ref<const Eigen::VectorXd>& /*y*/,
                               const Eigen::Ref<const Eigen::VectorXd>& /*yp*/, OutputFrame& frame) {
  for (std::size_t i = 0; i < model_.mooring.lines.size(); ++i) {
    frame[out_tension_ + static_cast<Eigen::Index>(i)] = workspace_.solutions[i].fairlead_tension();
  }
}

}  // namespace floatdock::simulation
