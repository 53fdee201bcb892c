#include "floatdock/hydraulics/pipe_network.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <limits>
#include <unordered_map>

#include "floatdock/core/errors.hpp"

namespace floatdock::hydraulics {
namespace {

constexpr double kPi = 3.141592653589793;

const char* kind_name(LinkKind kind) {
  switch (kind) {
    case LinkKind::kPipe: return "pipe";
    case LinkKind::kValve: return "valve";
    case LinkKind::kCheckValve: return "check valve";
    case LinkKind::kPump: return "pump";
    case LinkKind::kOrifice: return "orifice";
  }
  return "link";
}

[[noreturn]] void fail_link(const LinkSpec& link, const std::string& field,
                            const std::string& what) {
  throw InputError(std::string(kind_name(link.kind)) + " '" + link.name + "': " + field + " " +
                   what);
}

void require_link_positive(const LinkSpec& link, const char* field, double value,
                           const char* unit) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    fail_link(link, field, format_number(value) + " " + unit + "; expected a positive number");
  }
}

void require_link_nonnegative(const LinkSpec& link, const char* field, double value,
                              const char* unit) {
  if (!std::isfinite(value) || value < 0.0) {
    fail_link(link, field,
              format_number(value) + " " + unit + "; expected a nonnegative number");
  }
}

void require_option_positive(const char* field, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw InputError(std::string("network options: ") + field + " " + format_number(value) +
                     "; expected a positive number");
  }
}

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

int PipeNetwork::node_index(const std::string& name) const {
  const auto it = std::find(node_names.begin(), node_names.end(), name);
  if (it == node_names.end()) throw InputError("no node named '" + name + "'");
  return static_cast<int>(it - node_names.begin());
}

int PipeNetwork::link_index(const std::string& name) const {
  const auto it = std::find(link_names.begin(), link_names.end(), name);
  if (it == link_names.end()) throw InputError("no link named '" + name + "'");
  return static_cast<int>(it - link_names.begin());
}

PipeNetwork build_pipe_network(const NetworkSpec& spec) {
  const NetworkOptions& o = spec.options;
  require_option_positive("kinematic_viscosity", o.kinematic_viscosity);
  require_option_positive("g", o.g);
  require_option_positive("regularisation_velocity", o.regularisation_velocity);
  require_option_positive("pump_regularisation_fraction", o.pump_regularisation_fraction);
  require_option_positive("check_valve_band", o.check_valve_band);
  require_option_positive("gate_band", o.gate_band);
  require_option_positive("closed_link_conductance", o.closed_link_conductance);
  require_option_positive("density", o.density);
  require_option_positive("atmospheric_pressure", o.atmospheric_pressure);
  require_option_positive("limit_band", o.limit_band);
  if (!std::isfinite(o.vapour_pressure) || o.vapour_pressure < 0.0 ||
      !(o.vapour_pressure < o.atmospheric_pressure)) {
    throw InputError("network options: vapour_pressure " + format_number(o.vapour_pressure) +
                     " Pa; expected a value in [0, atmospheric_pressure)");
  }
  if (spec.nodes.size() < 2) {
    throw InputError("network: " + std::to_string(spec.nodes.size()) +
                     " nodes; expected at least 2");
  }
  if (spec.links.empty()) throw InputError("network: no links; expected at least 1");

  PipeNetwork net;
  net.options = o;
  std::unordered_map<std::string, int> node_of;
  std::unordered_map<std::string, std::string> owner;  // name -> "node" / "link"
  for (const NodeSpec& node : spec.nodes) {
    if (node.name.empty()) throw InputError("network: a node has an empty name");
    if (owner.count(node.name)) {
      throw InputError("node '" + node.name + "': name also used by another " +
                       owner[node.name] + "; expected names unique among nodes and links");
    }
    owner[node.name] = "node";
    node_of[node.name] = static_cast<int>(net.node_names.size());
    net.node_names.push_back(node.name);
    net.node_kinds.push_back(node.kind);
    if (node.kind == NodeKind::kJunction) {
      net.node_unknown.push_back(static_cast<int>(net.junction_nodes.size()));
      net.junction_nodes.push_back(static_cast<int>(net.node_names.size()) - 1);
    } else {
      for (const auto& [field, value] :
           {std::pair<const char*, double>{"entrance_loss_coefficient",
                                           node.entrance_loss_coefficient},
            std::pair<const char*, double>{"exit_loss_coefficient", node.exit_loss_coefficient}}) {
        if (!std::isfinite(value) || value < 0.0) {
          throw InputError("node '" + node.name + "': " + field + " " + format_number(value) +
                           "; expected a nonnegative loss coefficient K");
        }
      }
      net.node_unknown.push_back(static_cast<int>(net.boundary_nodes.size()));
      net.boundary_nodes.push_back(static_cast<int>(net.node_names.size()) - 1);
      net.boundary_entrance_loss.push_back(node.entrance_loss_coefficient);
      net.boundary_exit_loss.push_back(node.exit_loss_coefficient);
    }
  }
  if (net.boundary_nodes.empty()) {
    throw InputError(
        "network: no tank, sea chest or outlet node; expected at least one boundary node (given "
        "head)");
  }

  std::vector<int> degree(spec.nodes.size(), 0);
  for (const LinkSpec& s : spec.links) {
    if (s.name.empty()) throw InputError("network: a link has an empty name");
    if (owner.count(s.name)) {
      throw InputError(std::string(kind_name(s.kind)) + " '" + s.name +
                       "': name also used by another " + owner[s.name] +
                       "; expected names unique among nodes and links");
    }
    owner[s.name] = "link";
    for (const auto* end : {&s.from, &s.to}) {
      if (!node_of.count(*end)) {
        fail_link(s, end == &s.from ? "from" : "to",
                  "'" + *end + "' is not a node; expected the name of a network node");
      }
    }
    if (s.from == s.to) fail_link(s, "to", "'" + s.to + "' equals from; expected two nodes");
    LinkModel link;
    link.kind = s.kind;
    link.from = node_of[s.from];
    link.to = node_of[s.to];
    ++degree[link.from];
    ++degree[link.to];
    const int index = static_cast<int>(net.links.size());
    const double two_g = 2.0 * o.g;
    switch (s.kind) {
      case LinkKind::kPipe: {
        require_link_positive(s, "diameter", s.diameter, "m");
        require_link_positive(s, "length", s.length, "m");
        require_link_nonnegative(s, "roughness", s.roughness, "m");
        require_link_nonnegative(s, "loss_coefficient", s.loss_coefficient, "");
        link.area = 0.25 * kPi * s.diameter * s.diameter;
        const double nu_a_d = o.kinematic_viscosity * link.area / s.diameter;
        link.friction_coefficient =
            (s.length / s.diameter) / (two_g * link.area * link.area) * nu_a_d * nu_a_d;
        link.reynolds_per_flow = 1.0 / nu_a_d;
        link.relative_roughness = s.roughness / s.diameter;
        link.minor_resistance = s.loss_coefficient / (two_g * link.area * link.area);
        link.q_epsilon = o.regularisation_velocity * link.area;
        link.leak_factor = o.closed_link_conductance *
                           (link.friction_coefficient * 64.0 * link.reynolds_per_flow +
                            link.minor_resistance * link.q_epsilon);
        break;
      }
      case LinkKind::kValve: {
        require_link_positive(s, "diameter", s.diameter, "m");
        const auto& th = s.valve_opening;
        const auto& k = s.valve_loss_coefficient;
        if (th.empty() || th.size() != k.size()) {
          fail_link(s, "valve table",
                    "has " + std::to_string(th.size()) + " openings and " +
                        std::to_string(k.size()) +
                        " loss coefficients; expected the same number, at least 1");
        }
        for (std::size_t i = 0; i < th.size(); ++i) {
          if (!std::isfinite(th[i]) || th[i] < 0.0 || th[i] > 0.5 * kPi + 1e-12 ||
              (i > 0 && !(th[i] > th[i - 1]))) {
            fail_link(s, "valve_opening",
                      "[" + std::to_string(i) + "] " + format_number(th[i]) +
                          " rad; expected increasing openings in [0, π/2]");
          }
          if (!std::isfinite(k[i]) || !(k[i] > 0.0) || (i > 0 && k[i] > k[i - 1])) {
            fail_link(s, "valve_loss_coefficient",
                      "[" + std::to_string(i) + "] " + format_number(k[i]) +
                          "; expected positive values that do not increase as the valve opens");
          }
        }
        if (th.back() < 0.5 * kPi - 1e-9) {
          fail_link(s, "valve_opening",
                    "ends at " + format_number(th.back() * 180.0 / kPi) +
                        " deg; expected the table to reach 90 deg (fully open): K above the "
                        "last opening is not extrapolated");
        }
        link.area = 0.25 * kPi * s.diameter * s.diameter;
        link.minor_resistance = k.back() / (two_g * link.area * link.area);
        link.q_epsilon = o.regularisation_velocity * link.area;
        link.leak_factor = o.closed_link_conductance * link.minor_resistance * link.q_epsilon;
        link.kind_index = net.valve_count();
        link.table_begin = static_cast<int>(net.valve_table_opening.size());
        for (std::size_t i = 0; i < th.size(); ++i) {
          net.valve_table_opening.push_back(th[i]);
          net.valve_table_kappa.push_back(k.back() / k[i]);
        }
        link.table_end = static_cast<int>(net.valve_table_opening.size());
        net.valve_links.push_back(index);
        break;
      }
      case LinkKind::kCheckValve: {
        require_link_positive(s, "diameter", s.diameter, "m");
        if (!std::isfinite(s.loss_coefficient) || !(s.loss_coefficient > 0.0)) {
          fail_link(s, "loss_coefficient",
                    format_number(s.loss_coefficient) +
                        "; expected a positive K (the open valve's loss: about 1.2 for a DN500 "
                        "swing check valve, K = 100 f_T in Crane TP-410)");
        }
        link.area = 0.25 * kPi * s.diameter * s.diameter;
        link.minor_resistance = s.loss_coefficient / (two_g * link.area * link.area);
        link.q_epsilon = o.regularisation_velocity * link.area;
        link.leak_factor = o.closed_link_conductance * link.minor_resistance * link.q_epsilon;
        break;
      }
      case LinkKind::kPump: {
        require_link_positive(s, "shutoff_head", s.shutoff_head, "m");
        require_link_positive(s, "rated_flow", s.rated_flow, "m³/s");
        const double max_flow = s.max_flow.value_or(kDefaultRunoutRatio * s.rated_flow);
        if (!std::isfinite(max_flow) || !(max_flow > s.rated_flow)) {
          fail_link(s, "max_flow",
                    format_number(max_flow) + " m³/s; expected a run-out flow above the rated "
                    "flow " + format_number(s.rated_flow) + " m³/s");
        }
        const double npsh = s.npsh_required.value_or(default_npsh_required(s.rated_flow));
        if (!std::isfinite(npsh) || npsh < 0.0) {
          fail_link(s, "npsh_required",
                    format_number(npsh) + " m; expected a nonnegative NPSH (0: not checked)");
        }
        for (double p : s.position) {
          if (!std::isfinite(p)) fail_link(s, "position", "is not finite");
        }
        if (!std::isfinite(s.head_linear)) fail_link(s, "head_linear", "is not finite");
        if (!std::isfinite(s.head_quadratic) || !(s.head_quadratic < 0.0)) {
          fail_link(s, "head_quadratic",
                    format_number(s.head_quadratic) +
                        " s²/m⁵; expected a negative a₂ (a head that falls with flow)");
        }
        link.shutoff_head = s.shutoff_head;
        link.head_linear = s.head_linear;
        link.head_quadratic = s.head_quadratic;
        link.q_epsilon = o.pump_regularisation_fraction * s.rated_flow;
        link.rated_flow = s.rated_flow;
        link.max_flow = max_flow;
        link.npsh_required = npsh;
        link.kind_index = net.pump_count();
        net.pump_links.push_back(index);
        net.pump_rated_flow.push_back(s.rated_flow);
        net.pump_max_flow.push_back(max_flow);
        net.pump_npsh_required.push_back(npsh);
        net.pump_position.push_back(s.position);
        break;
      }
      case LinkKind::kOrifice: {
        require_link_positive(s, "area", s.area, "m²");
        require_link_positive(s, "discharge_coefficient", s.discharge_coefficient, "");
        link.area = s.area;
        link.minor_resistance =
            1.0 / (two_g * s.discharge_coefficient * s.discharge_coefficient * s.area * s.area);
        link.q_epsilon = o.regularisation_velocity * s.area;
        link.leak_factor = o.closed_link_conductance * link.minor_resistance * link.q_epsilon;
        link.kind_index = net.orifice_count();
        net.orifice_links.push_back(index);
        net.orifice_nominal_area.push_back(s.area);
        break;
      }
    }
    // Entrance and exit losses where a pipe or valve meets a boundary node (file comment).
    if (s.kind != LinkKind::kPump && s.kind != LinkKind::kOrifice) {
      const double per_k = 1.0 / (two_g * link.area * link.area);
      for (const int end : {link.from, link.to}) {
        if (net.node_kinds[end] == NodeKind::kJunction) continue;
        const int b = net.node_unknown[end];
        const double k_in = net.boundary_entrance_loss[b], k_out = net.boundary_exit_loss[b];
        // Positive Q leaves the from node (entrance) and enters the to node (exit).
        const double sign = end == link.to ? 1.0 : -1.0;
        link.boundary_loss += 0.5 * (k_out + k_in) * per_k;
        link.boundary_loss_skew += sign * 0.5 * (k_out - k_in) * per_k;
      }
    }
    net.links.push_back(link);
    net.link_names.push_back(s.name);
  }
  for (std::size_t i = 0; i < spec.nodes.size(); ++i) {
    if (degree[i] == 0) {
      throw InputError("node '" + spec.nodes[i].name +
                       "': no link connects this node; expected a connected node");
    }
  }
  // Every junction needs a path to a node of known head (tank, sea chest, outlet): otherwise
  // its head is undetermined and the Jacobian singular. Breadth-first from the boundary nodes.
  {
    std::vector<std::vector<int>> adjacent(spec.nodes.size());
    for (const auto& link : net.links) {
      adjacent[static_cast<std::size_t>(link.from)].push_back(link.to);
      adjacent[static_cast<std::size_t>(link.to)].push_back(link.from);
    }
    std::vector<char> reached(spec.nodes.size(), 0);
    std::vector<int> queue;
    for (std::size_t i = 0; i < spec.nodes.size(); ++i) {
      if (spec.nodes[i].kind != NodeKind::kJunction) {
        reached[i] = 1;
        queue.push_back(static_cast<int>(i));
      }
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for (int j : adjacent[static_cast<std::size_t>(queue[head])]) {
        if (!reached[static_cast<std::size_t>(j)]) {
          reached[static_cast<std::size_t>(j)] = 1;
          queue.push_back(j);
        }
      }
    }
    std::string cut_off;
    for (std::size_t i = 0; i < spec.nodes.size(); ++i) {
      if (!reached[i]) cut_off += (cut_off.empty() ? "'" : ", '") + spec.nodes[i].name + "'";
    }
    if (!cut_off.empty()) {
      throw InputError("junction " + cut_off +
                       ": no path to a tank, sea chest or outlet; expected every junction "
                       "connected to a node of known head");
    }
  }

  // Jacobian pattern: entries (column, row, kind, link), sorted column-major.
  const int nl = net.link_count();
  const int n = net.state_size();
  enum Tag { kFlow, kFrom, kTo, kFromContinuity, kToContinuity };
  std::vector<std::tuple<int, int, int, int>> entries;
  for (int l = 0; l < nl; ++l) {
    const LinkModel& link = net.links[l];
    entries.emplace_back(l, l, kFlow, l);
    if (net.node_kinds[link.from] == NodeKind::kJunction) {
      const int j = nl + net.node_unknown[link.from];
      entries.emplace_back(j, l, kFrom, l);
      entries.emplace_back(l, j, kFromContinuity, l);
    }
    if (net.node_kinds[link.to] == NodeKind::kJunction) {
      const int j = nl + net.node_unknown[link.to];
      entries.emplace_back(j, l, kTo, l);
      entries.emplace_back(l, j, kToContinuity, l);
    }
  }
  std::sort(entries.begin(), entries.end());
  net.column_starts.assign(n + 1, 0);
  net.slot_link_flow.assign(nl, -1);
  net.slot_link_from.assign(nl, -1);
  net.slot_link_to.assign(nl, -1);
  net.slot_from_continuity.assign(nl, -1);
  net.slot_to_continuity.assign(nl, -1);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const auto [column, row, tag, l] = entries[k];
    ++net.column_starts[column + 1];
    net.row_indices.push_back(row);
    const int slot = static_cast<int>(k);
    switch (tag) {
      case kFlow: net.slot_link_flow[l] = slot; break;
      case kFrom: net.slot_link_from[l] = slot; break;
      case kTo: net.slot_link_to[l] = slot; break;
      case kFromContinuity: net.slot_from_continuity[l] = slot; break;
      default: net.slot_to_continuity[l] = slot; break;
    }
  }
  for (int c = 0; c < n; ++c) net.column_starts[c + 1] += net.column_starts[c];

  std::vector<std::tuple<int, int, int, int>> boundary_entries;
  for (int l = 0; l < nl; ++l) {
    const LinkModel& link = net.links[l];
    if (net.node_kinds[link.from] != NodeKind::kJunction) {
      boundary_entries.emplace_back(net.node_unknown[link.from], l, kFrom, l);
    }
    if (net.node_kinds[link.to] != NodeKind::kJunction) {
      boundary_entries.emplace_back(net.node_unknown[link.to], l, kTo, l);
    }
  }
  std::sort(boundary_entries.begin(), boundary_entries.end());
  net.boundary_column_starts.assign(net.boundary_count() + 1, 0);
  net.boundary_slot_from.assign(nl, -1);
  net.boundary_slot_to.assign(nl, -1);
  for (std::size_t k = 0; k < boundary_entries.size(); ++k) {
    const auto [column, row, tag, l] = boundary_entries[k];
    ++net.boundary_column_starts[column + 1];
    net.boundary_row_indices.push_back(row);
    (tag == kFrom ? net.boundary_slot_from : net.boundary_slot_to)[l] = static_cast<int>(k);
  }
  for (int c = 0; c < net.boundary_count(); ++c) {
    net.boundary_column_starts[c + 1] += net.boundary_column_starts[c];
  }
  return net;
}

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

double default_npsh_required(double rated_flow) {
  return std::pow(kDefaultPumpRpm * std::sqrt(std::max(rated_flow, 0.0)) /
                      kDefaultSuctionSpecificSpeed,
                  4.0 / 3.0);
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
