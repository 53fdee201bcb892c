#include "floatdock/hydraulics/pipe_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "floatdock/core/errors.hpp"

namespace floatdock::hydraulics {
namespace {

constexpr double kPi = 3.141592653589793;

// φ(Q) = Q √(Q² + ε²) and φ'(Q).
inline void regularised_square(double q, double eps, double& phi, double& dphi) {
  const double root = std::sqrt(q * q + eps * eps);
  phi = q * root;
  dphi = (2.0 * q * q + eps * eps) / root;
}

// C¹ smoothstep of t ∈ ℝ clamped to [0, 1] and its derivative in t.
inline void smoothstep(double t, double& s, double& ds) {
  if (t <= 0.0) {
    s = 0.0;
    ds = 0.0;
  } else if (t >= 1.0) {
    s = 1.0;
    ds = 0.0;
  } else {
    s = t * t * (3.0 - 2.0 * t);
    ds = 6.0 * t * (1.0 - t);
  }
}

// γ(D) of a one-sided factor: p allows positive D, n negative D (see the header).
inline void one_sided(double d, double p, double n, double band, double& gamma,
                      double& dgamma) {
  if (p == n) {
    gamma = p;
    dgamma = 0.0;
    return;
  }
  double s = 0.0, ds = 0.0;
  const double t = p > n ? d / band : (d + band) / band;
  smoothstep(t, s, ds);
  gamma = n + (p - n) * s;
  dgamma = (p - n) * ds / band;
}

// C¹ smooth minimum of a and b over the band ε (> 0): exactly min(a, b) where |a − b| ≥ ε,
// a − (ε − (b − a))²/(4ε) between; the weights ∂/∂a and ∂/∂b (they sum to 1).
inline double smooth_min(double a, double b, double eps, double& da, double& db) {
  const double d = b - a;
  if (d >= eps) {
    da = 1.0;
    db = 0.0;
    return a;
  }
  if (d <= -eps) {
    da = 0.0;
    db = 1.0;
    return b;
  }
  const double w = (eps - d) / (2.0 * eps);
  da = 1.0 - w;
  db = w;
  return a - (eps - d) * (eps - d) / (4.0 * eps);
}

struct PumpEvaluation {
  double r = 0.0;          // the pump's row
  double dr_dq = 0.0;      // ∂r/∂Q
  double dr_dfrom = 0.0;   // ∂r/∂h_from (h_from = h_s, the suction head)
  double dr_dto = 0.0;     // ∂r/∂h_to
  double head = 0.0;       // H_eff = H(Q) − (a − r): the head the pump gives, m
  double npsh_available = 0.0, npsh_required = 0.0;  // m
  bool runout = false, cavitating = false;
};

// The pump's row at speed n, flow q, head difference d = h_from − h_to, suction head h_s and
// elevation z_p (the file comment of pipe_network.hpp): r = smin(smin(a, b_run), b_cav) with
// a = d + H(Q) (the curve), b_run = 10 n²H₀ (1 − Q/(n Q_max)) (the run-out) and
// b_cav = NPSH_a − NPSH_r(Q) (the suction), over the band ε = limit_band n²H₀.
PumpEvaluation evaluate_pump(const NetworkOptions& o, const LinkModel& link, double n, double q,
                             double d, double h_s, double z_p, bool limits = true) {
  PumpEvaluation e;
  double phi = 0.0, dphi = 0.0;
  regularised_square(q, link.q_epsilon, phi, dphi);
  const double curve = n * n * link.shutoff_head + n * link.head_linear * q +
                       link.head_quadratic * phi;
  const double dcurve = n * link.head_linear + link.head_quadratic * dphi;
  e.npsh_available = (o.atmospheric_pressure - o.vapour_pressure) / (o.density * o.g) + h_s - z_p;
  const double flow_ratio = q / link.rated_flow;
  e.npsh_required = 0.5 * link.npsh_required * (n * n + flow_ratio * flow_ratio);
  const double a = d + curve;
  e.r = a;
  e.dr_dq = dcurve;
  e.dr_dfrom = 1.0;
  e.dr_dto = -1.0;
  e.head = curve;
  if (!(n > 0.0) || !limits) return e;  // a stopped pump: the passive resistance of its curve
  const double scale = n * n * link.shutoff_head;
  const double eps = o.limit_band * scale;
  // Run-out: the curve continues vertically at n Q_max (b_run = 0 ⇔ Q = n Q_max); scaled so
  // that the band ε spans 0.1 % of n Q_max.
  const double limit = n * link.max_flow;
  const double b_run = 10.0 * scale * (1.0 - q / limit);
  const double db_run = -10.0 * scale / limit;
  double wa = 0.0, wr = 0.0;
  double r = smooth_min(a, b_run, eps, wa, wr);
  double dr_dq = wa * dcurve + wr * db_run, dr_dfrom = wa, dr_dto = -wa;
  e.runout = b_run < a;
  // The flags name the limit that binds: the least of the three laws.
  if (link.npsh_required > 0.0) {
    // Cavitation: the flow at which NPSH_a = NPSH_r (b_cav = 0), whatever head is left.
    const double b_cav = e.npsh_available - e.npsh_required;
    const double db_cav_dq = -link.npsh_required * q / (link.rated_flow * link.rated_flow);
    double w1 = 0.0, wc = 0.0;
    r = smooth_min(r, b_cav, eps, w1, wc);
    dr_dq = w1 * dr_dq + wc * db_cav_dq;
    dr_dfrom = w1 * dr_dfrom + wc;  // b_cav rises with h_s
    dr_dto = w1 * dr_dto;
    e.cavitating = b_cav < a && b_cav < b_run;
    e.runout = e.runout && b_run <= b_cav;
  }
  e.r = r;
  e.dr_dq = dr_dq;
  e.dr_dfrom = dr_dfrom;
  e.dr_dto = dr_dto;
  e.head = curve - (a - r);
  return e;
}

inline double node_head(const PipeNetwork& network, const NetworkInputs& inputs,
                        const Eigen::Ref<const Eigen::VectorXd>& x, int node) {
  const int index = network.node_unknown[node];
  return network.node_kinds[node] == NodeKind::kJunction ? x[network.link_count() + index]
                                                         : inputs.boundary_head[index];
}

struct LinkEvaluation {
  double r = 0.0;        // residual of the link row
  double dr_dfrom = 0.0; // ∂r/∂h_from
  double dr_dto = 0.0;   // ∂r/∂h_to (−∂r/∂h_from but for a cavitating pump)
  double dr_dq = 0.0;    // ∂r/∂Q
};

LinkEvaluation evaluate_link(const PipeNetwork& network, const NetworkWorkspace& workspace,
                             const NetworkInputs& inputs,
                             const Eigen::Ref<const Eigen::VectorXd>& x, int l) {
  const LinkModel& link = network.links[l];
  const double q = x[l];
  const double dh = node_head(network, inputs, x, link.from) -
                    node_head(network, inputs, x, link.to);
  LinkEvaluation out;
  if (link.kind == LinkKind::kPump) {
    const PumpEvaluation e = evaluate_pump(
        network.options, link, workspace.pump_speed[link.kind_index], q, dh,
        node_head(network, inputs, x, link.from), inputs.pump_elevation[link.kind_index],
        workspace.pump_limits);
    out.r = e.r;
    out.dr_dfrom = e.dr_dfrom;
    out.dr_dto = e.dr_dto;
    out.dr_dq = e.dr_dq;
    return out;
  }
  double resistance = 0.0, dresistance = 0.0;
  double boundary = 0.0, dboundary = 0.0;  // R_b(Q) and R_b'(Q)
  {
    double phi = 0.0, dphi = 0.0;
    regularised_square(q, link.q_epsilon, phi, dphi);
    resistance = link.minor_resistance * phi;
    dresistance = link.minor_resistance * dphi;
    boundary = link.boundary_loss * phi + link.boundary_loss_skew * q * q;
    dboundary = link.boundary_loss * dphi + 2.0 * link.boundary_loss_skew * q;
  }
  if (link.kind == LinkKind::kPipe) {
    const double re = std::abs(q) * link.reynolds_per_flow;
    const FrictionPsi psi = friction_psi(re, link.relative_roughness, network.options.friction_law);
    resistance += link.friction_coefficient * psi.psi * (q < 0.0 ? -1.0 : 1.0);
    dresistance += link.friction_coefficient * psi.dpsi_dre * link.reynolds_per_flow;
  }
  const double d = dh;
  // Boundary gates (a tank that cannot give or take water) act on the whole link, leak
  // included, so that an empty tank loses nothing and a full one takes nothing; the
  // check valve's gate acts on the open conductance only (a closed link keeps its leak).
  double gate = 1.0, dgate = 0.0;
  const double band = network.options.gate_band;
  if (network.node_kinds[link.from] != NodeKind::kJunction) {
    const int b = network.node_unknown[link.from];
    double g = 0.0, dg = 0.0;
    one_sided(d, inputs.outflow_factor[b], inputs.inflow_factor[b], band, g, dg);
    dgate = dgate * g + gate * dg;
    gate *= g;
  }
  if (network.node_kinds[link.to] != NodeKind::kJunction) {
    const int b = network.node_unknown[link.to];
    double g = 0.0, dg = 0.0;
    one_sided(d, inputs.inflow_factor[b], inputs.outflow_factor[b], band, g, dg);
    dgate = dgate * g + gate * dg;
    gate *= g;
  }
  double check = 1.0, dcheck = 0.0;
  if (link.kind == LinkKind::kCheckValve) {
    one_sided(d, 1.0, 0.0, network.options.check_valve_band, check, dcheck);
  }
  const double kappa = workspace.link_kappa[l];
  const double open = check * kappa + link.leak_factor;
  const double a = gate * open;
  // The boundary loss weighs with the link's opening κ + κ_leak but not with its one-sided
  // factors (so a·D stays monotone in D): open, (κ + κ_leak)(D − R_b) = R; gated, R + κ R_b = 0.
  const double weight = kappa + link.leak_factor;
  out.r = a * d - resistance - weight * boundary;
  out.dr_dfrom = a + (dgate * open + gate * dcheck * kappa) * d;
  out.dr_dto = -out.dr_dfrom;
  out.dr_dq = -dresistance - weight * dboundary;
  return out;
}

void prepare(const PipeNetwork& network, NetworkWorkspace& workspace,
             const NetworkInputs& inputs) {
  for (int v = 0; v < network.valve_count(); ++v) {
    double kappa = 0.0, dkappa = 0.0;
    valve_kappa(network, v, effective_valve_opening(inputs, v), kappa, dkappa);
    workspace.link_kappa[network.valve_links[v]] = kappa;
  }
  for (int o = 0; o < network.orifice_count(); ++o) {
    const double ratio = inputs.orifice_area[o] / network.orifice_nominal_area[o];
    workspace.link_kappa[network.orifice_links[o]] = ratio * ratio;
  }
  for (int p = 0; p < network.pump_count(); ++p) {
    workspace.pump_speed[p] = effective_pump_speed(inputs, p);
  }
}

void check_size(const char* field, Eigen::Index size, int expected) {
  if (size != expected) {
    throw InputError(std::string("network inputs: ") + field + " has " +
                     std::to_string(size) + " entries; expected " + std::to_string(expected));
  }
}

void check_range(const char* field, const Eigen::VectorXd& values, double low, double high,
                 const char* unit) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]) || values[i] < low || values[i] > high) {
      throw InputError(std::string("network inputs: ") + field + "[" + std::to_string(i) +
                       "] " + format_number(values[i]) + " " + unit + "; expected a value in [" +
                       format_number(low) + ", " + format_number(high) + "]");
    }
  }
}

}  // namespace

NetworkInputs default_inputs(const PipeNetwork& network) {
  NetworkInputs in;
  const int nb = network.boundary_count(), nv = network.valve_count(),
            np = network.pump_count(), no = network.orifice_count();
  in.boundary_head = Eigen::VectorXd::Zero(nb);
  in.outflow_factor = Eigen::VectorXd::Ones(nb);
  in.inflow_factor = Eigen::VectorXd::Ones(nb);
  in.valve_opening = Eigen::VectorXd::Constant(nv, 0.5 * kPi);
  in.pump_speed = Eigen::VectorXd::Ones(np);
  in.orifice_area = Eigen::VectorXd(no);
  for (int o = 0; o < no; ++o) in.orifice_area[o] = network.orifice_nominal_area[o];
  in.pump_failed.assign(np, false);
  in.valve_stuck.assign(nv, false);
  in.valve_stuck_opening = Eigen::VectorXd::Constant(nv, 0.5 * kPi);
  in.pump_elevation = Eigen::VectorXd(np);
  for (int p = 0; p < np; ++p) in.pump_elevation[p] = network.pump_position[p][2];
  return in;
}

void check_inputs(const PipeNetwork& network, const NetworkInputs& in) {
  const int nb = network.boundary_count(), nv = network.valve_count(),
            np = network.pump_count(), no = network.orifice_count();
  check_size("boundary_head", in.boundary_head.size(), nb);
  check_size("outflow_factor", in.outflow_factor.size(), nb);
  check_size("inflow_factor", in.inflow_factor.size(), nb);
  check_size("valve_opening", in.valve_opening.size(), nv);
  check_size("valve_stuck_opening", in.valve_stuck_opening.size(), nv);
  check_size("valve_stuck", static_cast<Eigen::Index>(in.valve_stuck.size()), nv);
  check_size("pump_speed", in.pump_speed.size(), np);
  check_size("pump_failed", static_cast<Eigen::Index>(in.pump_failed.size()), np);
  check_size("orifice_area", in.orifice_area.size(), no);
  check_size("pump_elevation", in.pump_elevation.size(), np);
  const double inf = std::numeric_limits<double>::infinity();
  check_range("boundary_head", in.boundary_head, -inf, inf, "m");
  check_range("outflow_factor", in.outflow_factor, 0.0, 1.0, "");
  check_range("inflow_factor", in.inflow_factor, 0.0, 1.0, "");
  check_range("valve_opening", in.valve_opening, 0.0, 0.5 * kPi + 1e-9, "rad");
  check_range("valve_stuck_opening", in.valve_stuck_opening, 0.0, 0.5 * kPi + 1e-9, "rad");
  check_range("pump_speed", in.pump_speed, 0.0, 10.0, "");
  check_range("orifice_area", in.orifice_area, 0.0, inf, "m²");
  check_range("pump_elevation", in.pump_elevation, -inf, inf, "m");
}

double effective_valve_opening(const NetworkInputs& inputs, int valve) {
  const double opening = inputs.valve_stuck[valve] ? inputs.valve_stuck_opening[valve]
                                                   : inputs.valve_opening[valve];
  return std::clamp(opening, 0.0, 0.5 * kPi);
}

double effective_pump_speed(const NetworkInputs& inputs, int pump) {
  return inputs.power_loss || inputs.pump_failed[pump] ? 0.0 : inputs.pump_speed[pump];
}

void valve_kappa(const PipeNetwork& network, int valve, double opening, double& kappa,
                 double& dkappa_dopening) {
  const LinkModel& link = network.links[network.valve_links[valve]];
  const double* th = network.valve_table_opening.data();
  const double* ka = network.valve_table_kappa.data();
  const int first = link.table_begin, last = link.table_end - 1;
  if (opening >= th[last]) {
    kappa = ka[last];
    dkappa_dopening = 0.0;
    return;
  }
  if (opening <= th[first]) {
    if (th[first] > 0.0) {
      // Quartic to closed: a cracking disc's flow area grows as 1 − cos θ ≈ θ²/2, so
      // κ = (A/A_open)² ∝ θ⁴ and Q ∝ √κ ∝ θ² starts smoothly (a linear κ would give Q ∝ √θ,
      // whose infinite slope at θ = 0 stalls Newton).
      const double u = std::max(opening, 0.0) / th[first];
      const double u2 = u * u;
      kappa = ka[first] * u2 * u2;
      dkappa_dopening = 4.0 * ka[first] * u2 * u / th[first];
    } else {
      kappa = ka[first];
      dkappa_dopening = 0.0;
    }
    return;
  }
  int k = first;
  while (k + 1 < last && opening >= th[k + 1]) ++k;
  const double slope = (std::log(ka[k + 1]) - std::log(ka[k])) / (th[k + 1] - th[k]);
  kappa = std::exp(std::log(ka[k]) + slope * (opening - th[k]));
  dkappa_dopening = kappa * slope;
}

NetworkWorkspace::NetworkWorkspace(const PipeNetwork& network)
    : link_kappa(Eigen::VectorXd::Ones(network.link_count())),
      pump_speed(Eigen::VectorXd::Zero(network.pump_count())) {}

void network_residual(const PipeNetwork& network, NetworkWorkspace& workspace,
                      const NetworkInputs& inputs, const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> r) {
  prepare(network, workspace, inputs);
  const int nl = network.link_count();
  r.tail(network.junction_count()).setZero();
  for (int l = 0; l < nl; ++l) {
    r[l] = evaluate_link(network, workspace, inputs, x, l).r;
    const LinkModel& link = network.links[l];
    if (network.node_kinds[link.from] == NodeKind::kJunction) {
      r[nl + network.node_unknown[link.from]] -= x[l];
    }
    if (network.node_kinds[link.to] == NodeKind::kJunction) {
      r[nl + network.node_unknown[link.to]] += x[l];
    }
  }
}

void network_residual_jacobian(const PipeNetwork& network, NetworkWorkspace& workspace,
                               const NetworkInputs& inputs,
                               const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::VectorXd> values) {
  prepare(network, workspace, inputs);
  const int nl = network.link_count();
  r.tail(network.junction_count()).setZero();
  for (int l = 0; l < nl; ++l) {
    const LinkEvaluation e = evaluate_link(network, workspace, inputs, x, l);
    r[l] = e.r;
    values[network.slot_link_flow[l]] = e.dr_dq;
    const LinkModel& link = network.links[l];
    if (network.slot_link_from[l] >= 0) {
      values[network.slot_link_from[l]] = e.dr_dfrom;
      values[network.slot_from_continuity[l]] = -1.0;
      r[nl + network.node_unknown[link.from]] -= x[l];
    }
    if (network.slot_link_to[l] >= 0) {
      values[network.slot_link_to[l]] = e.dr_dto;
      values[network.slot_to_continuity[l]] = 1.0;
      r[nl + network.node_unknown[link.to]] += x[l];
    }
  }
}

void network_boundary_jacobian(const PipeNetwork& network, NetworkWorkspace& workspace,
                               const NetworkInputs& inputs,
                               const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> values) {
  prepare(network, workspace, inputs);
  for (int l = 0; l < network.link_count(); ++l) {
    if (network.boundary_slot_from[l] < 0 && network.boundary_slot_to[l] < 0) continue;
    const LinkEvaluation e = evaluate_link(network, workspace, inputs, x, l);
    if (network.boundary_slot_from[l] >= 0) values[network.boundary_slot_from[l]] = e.dr_dfrom;
    if (network.boundary_slot_to[l] >= 0) values[network.boundary_slot_to[l]] = e.dr_dto;
  }
}

void pump_heads(const PipeNetwork& network, const NetworkInputs& inputs,
                const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> heads) {
  for (int p = 0; p < network.pump_count(); ++p) {
    const int l = network.pump_links[p];
    const LinkModel& link = network.links[l];
    const double h_s = node_head(network, inputs, x, link.from);
    heads[p] = evaluate_pump(network.options, link, effective_pump_speed(inputs, p), x[l],
                             h_s - node_head(network, inputs, x, link.to), h_s,
                             inputs.pump_elevation[p])
                   .head;
  }
}

void pump_conditions(const PipeNetwork& network, const NetworkInputs& inputs,
                     const Eigen::Ref<const Eigen::VectorXd>& x,
                     Eigen::Ref<Eigen::VectorXd> npsh_available,
                     Eigen::Ref<Eigen::VectorXd> npsh_required, Eigen::Ref<Eigen::VectorXd> runout,
                     Eigen::Ref<Eigen::VectorXd> cavitating) {
  for (int p = 0; p < network.pump_count(); ++p) {
    const int l = network.pump_links[p];
    const LinkModel& link = network.links[l];
    const double h_s = node_head(network, inputs, x, link.from);
    const PumpEvaluation e =
        evaluate_pump(network.options, link, effective_pump_speed(inputs, p), x[l],
                      h_s - node_head(network, inputs, x, link.to), h_s, inputs.pump_elevation[p]);
    npsh_available[p] = e.npsh_available;
    npsh_required[p] = e.npsh_required;
    runout[p] = e.runout ? 1.0 : 0.0;
    cavitating[p] = e.cavitating ? 1.0 : 0.0;
  }
}

void boundary_inflows(const PipeNetwork& network, const Eigen::Ref<const Eigen::VectorXd>& x,
                      Eigen::Ref<Eigen::VectorXd> inflows) {
  inflows.setZero();
  for (int l = 0; l < network.link_count(); ++l) {
    const LinkModel& link = network.links[l];
    if (network.node_kinds[link.from] != NodeKind::kJunction) {
      inflows[network.node_unknown[link.from]] -= x[l];
    }
    if (network.node_kinds[link.to] != NodeKind::kJunction) {
      inflows[network.node_unknown[link.to]] += x[l];
    }
  }
}

void node_heads(const PipeNetwork& network, const NetworkInputs& inputs,
                const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> heads) {
  for (int i = 0; i < network.node_count(); ++i) heads[i] = node_head(network, inputs, x, i);
}

void initial_state(const PipeNetwork& network, const NetworkInputs& inputs,
                   Eigen::Ref<Eigen::VectorXd> x) {
  for (int l = 0; l < network.link_count(); ++l) {
    const LinkModel& link = network.links[l];
    switch (link.kind) {
      case LinkKind::kPump:
        x[l] = effective_pump_speed(inputs, link.kind_index) * network.pump_rated_flow[link.kind_index];
        break;
      case LinkKind::kOrifice: x[l] = 0.0; break;
      case LinkKind::kValve: {
        // A closed valve starts at zero flow (EPANET's QZERO for closed links).
        double kappa = 0.0, dkappa = 0.0;
        valve_kappa(network, link.kind_index, effective_valve_opening(inputs, link.kind_index),
                    kappa, dkappa);
        x[l] = kappa > 0.0 ? link.area * 1.0 : 0.0;
        break;
      }
      default: x[l] = link.area * 1.0; break;
    }
  }
  const double mean = inputs.boundary_head.size() > 0 ? inputs.boundary_head.mean() : 0.0;
  x.tail(network.junction_count()).setConstant(mean);
}

}  // namespace floatdock::hydraulics
