#pragma once
/// @file girder_component.hpp
/// The dock girder's bending in the coupled DAE (docs/physics.md §9; girder_coupling.hpp): a
/// Timoshenko beam at the slab stations loaded by the slabs' buoyancy, the lightship, the rail
/// cranes, the tank water, the block reactions and the d'Alembert inertia. One-way: the beam
/// is solved under the rigid dock's loads at the outputs only. Two-way: inside every residual
/// the deflection consistent with the loads of the deflected dock is found by modified Newton
/// (the hull's stations and the blocks' tops move with it), warm-started from the last
/// accepted deflection; the dock and the blocks read it (CouplingContext::station_offsets).
/// With the vessel's hull girder (VesselModel::girder) the component holds both girders:
/// one-way, the vessel's beam is solved under the rigid vessel's loads at the outputs; two-way,
/// each iteration solves both beams in one system joined by the blocks' contact stiffness
/// (structure::BeamPairSolver), the vessel's slabs and its bottom at the blocks following its
/// deflection (CouplingContext::vessel_station_offsets, vessel_bottom_deflection).

#include <memory>
#include <optional>

#include "floatdock/structure/beam_pair.hpp"
#include "floatdock/simulation/component.hpp"
#include "floatdock/simulation/coupling_context.hpp"
#include "floatdock/simulation/girder_coupling.hpp"

namespace floatdock::simulation {

class GirderComponent final : public Component {
 public:
  GirderComponent(const CoupledModel& model, CouplingContext& context);

  const char* name() const override { return "girder"; }
  void declare_outputs(OutputCatalog& catalog) override;
  /// Two-way: the accepted deflection, the current one and the springs of the factorised
  /// tangent (their bits shape the next solves); one-way: nothing.
  std::vector<double> save() const override;
  void restore(const std::vector<double>& values) override;
  bool solve(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
             const Eigen::Ref<const Eigen::VectorXd>& yp) override;
  void accept() override;
  void reject() override;
  void outputs(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
               const Eigen::Ref<const Eigen::VectorXd>& yp, OutputFrame& frame) override;

  bool two_way() const { return two_way_; }
  const Eigen::VectorXd& stations() const { return girder_.stations(); }  ///< m
  /// The vessel girder's stations (m, vessel body x); empty for a rigid vessel.
  Eigen::VectorXd vessel_stations() const;
  long factorizations() const;

 private:
  // The vessel's bottom at the blocks as its girder deflects it.
  class VesselBottom final : public contact::BottomDeflection {
   public:
    explicit VesselBottom(const GirderSolver& girder) : girder_(girder) {}
    double at(double x) const override { return girder_.deflection_at(x); }

   private:
    const GirderSolver& girder_;
  };

  const CoupledModel& model_;
  bool two_way_ = false;
  GirderSolver girder_;
  Eigen::VectorXd base_;  // two-way: the deflection at the last accepted residual
  GirderOutputs out_;
  int out_first_ = 0;
  Eigen::Index monitored_ = 0;  // the station amidships
  // The vessel's hull girder (null for a rigid vessel) and the joint solve of both.
  std::optional<GirderModel> vessel_model_;
  std::unique_ptr<GirderSolver> vessel_;
  std::unique_ptr<VesselBottom> vessel_bottom_;
  std::unique_ptr<structure::BeamPairSolver> pair_;
  Eigen::VectorXd vessel_base_;       // two-way: its displacements at the last accepted residual
  Eigen::VectorXd block_x_, block_force_;  // per block: contact x on the vessel, force on it
  Eigen::VectorXd dock_springs_, vessel_springs_;
  std::vector<structure::BeamLink> links_;
  std::vector<Eigen::Index> link_block_;  // per link of links_: its block
  Eigen::VectorXd link_before_, link_after_, vessel_before_;  // the predicted force change
  GirderOutputs vessel_out_;
  int vessel_out_first_ = -1;

  void assemble(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y, bool blocks);
  void assemble_vessel(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y,
                       bool blocks);
  void update_pair_tangent(CouplingContext& c, bool blocks, bool refresh);
  bool solve_pair(CouplingContext& c, const Eigen::Ref<const Eigen::VectorXd>& y);
  void restore_pair(const std::vector<double>& values, std::size_t dock_size);
  bool vessel_clear_of_water(const CouplingContext& c) const;
};

}  // namespace floatdock::simulation
