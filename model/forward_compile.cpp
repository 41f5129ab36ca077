#include "model/forward_compile.hpp"

#include <cmath>
#include <initializer_list>
#include <optional>
#include <stdexcept>

#include "common/error.hpp"
#include "common/output.hpp"
#include "dynamics/equations.hpp"
#include "kane/rotation.hpp"
#include "model/ligament_set.hpp"
#include "model/load_history.hpp"

namespace jointload::model {
namespace {

using dynamics::BodyId;
using dynamics::JointKind;
using dynamics::kGround;
using dynamics::PointId;
using Vector = Eigen::VectorXd;

constexpr double kDeg = M_PI / 180.0;

// A value whose key carries its unit: the one of `keys` present (two present is an error), with
// its factor to SI; nullopt when none is.
struct UnitKey {
  const char* key;
  double to_si;
};
struct UnitValue {
  YamlNode node;
  double to_si;
};
std::optional<UnitValue> unit_value(const YamlNode& map, std::initializer_list<UnitKey> keys) {
  std::optional<UnitValue> found;
  std::string first;
  for (const UnitKey& k : keys)
    if (map.has(k.key)) {
      if (found) map.child(k.key).fail("give one of '" + first + "' and '" + k.key + "'");
      found = UnitValue{map.child(k.key), k.to_si};
      first = k.key;
    }
  return found;
}

double scalar_in(const YamlNode& map, std::initializer_list<UnitKey> keys, const Builder& b,
                 double fallback = 0.0) {
  const auto v = unit_value(map, keys);
  return v ? v->to_si * b.number(v->node) : fallback;
}

Eigen::Vector3d vector_in(const YamlNode& map, std::initializer_list<UnitKey> keys,
                          const Builder& b) {
  const auto v = unit_value(map, keys);
  return v ? Eigen::Vector3d(v->to_si * b.vector3(v->node)) : Eigen::Vector3d::Zero();
}

kane::RotationSequence sequence(const YamlNode& node) {
  std::vector<std::pair<std::string, kane::RotationSequence>> sequences;
  for (const kane::RotationSequence s : kane::kAllRotationSequences)
    sequences.emplace_back(kane::to_string(s), s);
  return node.choice(sequences);
}

struct Compiler {
  Builder& b;
  ForwardDescription& out;
  std::vector<PointId> forward_point;  // kane point index -> forward point

  dynamics::ForwardModel& fm() { return out.model; }
  PointId point(const YamlNode& name) const {
    return forward_point.at(static_cast<std::size_t>(b.point(name).index));
  }

  void read_joint(const std::string& name, const YamlNode& spec) {
    dynamics::Joint j;
    j.name = name;
    j.kind = spec.choice<JointKind>("type", {{"revolute", JointKind::Revolute},
                                             {"prismatic", JointKind::Prismatic},
                                             {"spherical", JointKind::Spherical},
                                             {"free", JointKind::Free}});
    const YamlNode child_node = spec.child("child"), parent_node = spec.child("parent");
    j.child = b.body(child_node);
    j.parent = b.body(parent_node);
    if (j.child == kGround) child_node.fail("ground cannot move");
    if (fm().body(j.child).joint >= 0)
      child_node.fail("body '" + child_node.text() + "' already has a joint ('" +
                      fm().joints()[static_cast<std::size_t>(fm().body(j.child).joint)].name +
                      "')");
    if (j.parent == j.child) parent_node.fail("a body cannot be its own parent");
    if (j.parent != kGround && fm().body(j.parent).joint < 0)
      parent_node.fail("body '" + parent_node.text() +
                       "' has no joint yet: list its joint before this one (parents first)");
    const Eigen::Vector3d parent_at =
        spec.has("parent_at_m") ? b.vector3(spec.child("parent_at_m")) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d child_at =
        spec.has("child_at_m") ? b.vector3(spec.child("child_at_m")) : Eigen::Vector3d::Zero();
    j.parent_offset = parent_at - b.from_origin_to_mass_centre(j.parent);
    j.child_offset = child_at - b.from_origin_to_mass_centre(j.child);
    if (const auto o = spec.optional("orientation")) {
      const kane::RotationSequence s = sequence(o->child("sequence"));
      const auto angles = unit_value(*o, {{"angles_deg", kDeg}, {"angles_rad", 1.0}});
      if (!angles) o->fail("give 'angles_deg' or 'angles_rad'");
      const Eigen::Vector3d a = angles->to_si * b.vector3(angles->node);
      j.parent_orientation = kane::rotation_matrix(s, a);
    }
    const bool one = j.kind == JointKind::Revolute || j.kind == JointKind::Prismatic;
    if (one) {
      const Eigen::Vector3d axis = b.vector3(spec.child("axis"));
      if (!(axis.norm() > 0.0) || !std::isfinite(axis.norm()))
        spec.child("axis").fail("the axis must be finite and not zero");
      j.axis = axis.normalized();
    } else {
      j.sequence = sequence(spec.child("sequence"));
    }
    // Initial coordinates and rates, and the coordinates' names.
    std::vector<double> q, qd;
    std::vector<ForwardCoordinate> names;
    const std::optional<YamlNode> initial = spec.optional("initial");
    const auto scalar = [&](std::initializer_list<UnitKey> keys) {
      return initial ? scalar_in(*initial, keys, b) : 0.0;
    };
    const auto vector = [&](std::initializer_list<UnitKey> keys) {
      return initial ? vector_in(*initial, keys, b) : Eigen::Vector3d::Zero();
    };
    const auto angles = [&](const std::string& stem) {
      const Eigen::Vector3d a = vector({{"angles_deg", kDeg}, {"angles_rad", 1.0}});
      const Eigen::Vector3d r = vector({{"rates_deg_s", kDeg}, {"rates_rad_s", 1.0}});
      for (int i = 0; i < 3; ++i) {
        q.push_back(a[i]);
        qd.push_back(r[i]);
        names.push_back({stem + std::to_string(i + 1), true});
      }
    };
    switch (j.kind) {
      case JointKind::Revolute:
        q.push_back(scalar({{"angle_deg", kDeg}, {"angle_rad", 1.0}}));
        qd.push_back(scalar({{"rate_deg_s", kDeg}, {"rate_rad_s", 1.0}}));
        names.push_back({name + "_angle", true});
        break;
      case JointKind::Prismatic:
        q.push_back(scalar({{"position_m", 1.0}}));
        qd.push_back(scalar({{"speed_m_s", 1.0}}));
        names.push_back({name + "_position", false});
        break;
      case JointKind::Spherical:
        angles(name + "_angle");
        break;
      case JointKind::Free: {
        const Eigen::Vector3d p = vector({{"position_m", 1.0}});
        const Eigen::Vector3d v = vector({{"velocity_m_s", 1.0}});
        for (int i = 0; i < 3; ++i) {
          q.push_back(p[i]);
          qd.push_back(v[i]);
          names.push_back({name + "_" + std::string(1, char('x' + i)), false});
        }
        angles(name + "_angle");
        break;
      }
    }
    at_entry(spec, [&] { return fm().add_joint(j); });
    const Eigen::Index n0 = out.q0.size();
    out.q0.conservativeResize(n0 + static_cast<Eigen::Index>(q.size()));
    out.qd0.conservativeResize(n0 + static_cast<Eigen::Index>(q.size()));
    for (std::size_t i = 0; i < q.size(); ++i) {
      out.q0[n0 + static_cast<Eigen::Index>(i)] = q[i];
      out.qd0[n0 + static_cast<Eigen::Index>(i)] = qd[i];
    }
    out.coordinates.insert(out.coordinates.end(), names.begin(), names.end());
  }

  void read_springs(const YamlNode& root) {
    const auto springs = root.optional("springs");
    if (!springs) return;
    for (const auto& [name, spec] : springs->entries()) {
      const YamlNode between = spec.child("between");
      if (!between.is_sequence() || between.size() != 2) between.fail("expected [POINT, POINT]");
      dynamics::PointSpring s;
      s.name = name;
      s.a = point(between.at(0));
      s.b = point(between.at(1));
      // A named reference: clang 14 cannot capture a structured binding in a lambda.
      const YamlNode& entry = spec;
      const auto non_negative = [&](const char* key, double fallback) {
        if (!entry.has(key)) return fallback;
        const double v = b.number(entry.child(key));
        if (!(v >= 0.0)) entry.child(key).fail("must be >= 0");
        return v;
      };
      s.law.stiffness_N_per_m = non_negative("stiffness_N_per_m", -1.0);
      if (s.law.stiffness_N_per_m < 0.0) spec.child("stiffness_N_per_m");  // required: fails
      s.law.free_length_m = non_negative("free_length_m", 0.0);
      s.law.damping_N_s_per_m = non_negative("damping_N_s_per_m", 0.0);
      if (const auto mode = spec.optional("mode"))
        s.law.mode =
            mode->choice<forces::SpringMode>({{"two_way", forces::SpringMode::kTwoWay},
                                              {"tension_only", forces::SpringMode::kTensionOnly}});
      else
        s.law.mode = forces::SpringMode::kTwoWay;
      at_entry(spec, [&] { fm().add_spring(s); });
    }
  }

  int joint_index(const YamlNode& name) const {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < out.model.joints().size(); ++i) {
      if (out.model.joints()[i].name == name.text()) return static_cast<int>(i);
      names.push_back(out.model.joints()[i].name);
    }
    const std::string near = closest_name(name.text(), names);
    name.fail("no joint '" + name.text() + "'" +
              (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }

  void read_coordinate_springs(const YamlNode& root) {
    const auto springs = root.optional("coordinate_springs");
    if (!springs) return;
    for (const auto& [name, spec] : springs->entries()) {
      const dynamics::Joint& joint =
          out.model.joints()[static_cast<std::size_t>(joint_index(spec.child("joint")))];
      const int count = dynamics::coordinate_count(joint.kind);
      const long index = spec.integer_or("coordinate", 1);
      if (index < 1 || index > count)
        spec.child("coordinate")
            .fail("joint '" + joint.name + "' has coordinates 1.." + std::to_string(count));
      dynamics::CoordinateSpring s;
      s.name = name;
      s.coordinate = joint.first_coordinate + static_cast<int>(index) - 1;
      const bool angular = out.coordinates[static_cast<std::size_t>(s.coordinate)].angular;
      const std::string stiffness_key = angular ? "stiffness_N_m_per_rad" : "stiffness_N_per_m";
      s.stiffness = b.number(spec.child(stiffness_key));
      s.rest = angular ? scalar_in(spec, {{"rest_deg", kDeg}, {"rest_rad", 1.0}}, b)
                       : scalar_in(spec, {{"rest_m", 1.0}}, b);
      const std::string damping_key = angular ? "damping_N_m_s_per_rad" : "damping_N_s_per_m";
      s.damping = spec.has(damping_key) ? b.number(spec.child(damping_key)) : 0.0;
      if (!(s.stiffness >= 0.0)) spec.child(stiffness_key).fail("must be >= 0");
      if (!(s.damping >= 0.0)) spec.child(damping_key).fail("must be >= 0");
      at_entry(spec, [&] { fm().add_coordinate_spring(s); });
    }
  }

  LoadHistory read_history(const YamlNode& spec, const std::string& unit) {
    LoadHistory h;
    const bool has_value = spec.has("value_" + unit), has_pulse = spec.has("pulse"),
               has_table = spec.has("table");
    if (int(has_value) + int(has_pulse) + int(has_table) != 1)
      spec.fail("give one of 'value_" + unit + "', 'pulse' and 'table'");
    if (has_value) {
      h.value = b.vector3(spec.child("value_" + unit));
    } else if (has_pulse) {
      const YamlNode p = spec.child("pulse");
      h.kind = LoadHistory::Kind::Pulse;
      h.shape = p.choice<PulseShape>("shape", {{"rectangular", PulseShape::Rectangular},
                                               {"half_sine", PulseShape::HalfSine},
                                               {"haversine", PulseShape::Haversine}});
      h.start_s = p.has("start_s") ? b.number(p.child("start_s")) : 0.0;
      h.duration_s = b.positive(p.child("duration_s"));
      h.value = b.vector3(p.child("peak_" + unit));
    } else {
      const YamlNode t = spec.child("table");
      h.kind = LoadHistory::Kind::Table;
      const YamlNode times = t.child("time_s"), values = t.child("value_" + unit);
      for (const YamlNode& item : times.items()) h.times_s.push_back(b.number(item));
      for (const YamlNode& item : values.items()) h.values.push_back(b.vector3(item));
      if (h.times_s.size() < 2) times.fail("a table needs at least 2 times");
      if (h.values.size() != h.times_s.size())
        values.fail("has " + std::to_string(h.values.size()) + " rows for " +
                    std::to_string(h.times_s.size()) + " times");
      for (std::size_t i = 1; i < h.times_s.size(); ++i)
        if (!(h.times_s[i] > h.times_s[i - 1])) times.at(i).fail("times must increase");
    }
    return h;
  }

  void read_applied_loads(const YamlNode& root) {
    const auto loads = root.optional("applied_loads");
    if (!loads) return;
    for (const YamlNode& spec : loads->items()) {
      dynamics::KnownLoad l;
      l.name = spec.text("name");
      const bool force = spec.has("force");
      if (force == spec.has("torque")) spec.fail("give one of 'force: BODY' and 'torque: BODY'");
      const YamlNode body_node = spec.child(force ? "force" : "torque");
      const BodyId body = b.body(body_node);
      if (body == kGround) body_node.fail("a load acts on a moving body, not on ground");
      l.is_torque = !force;
      if (force) {
        const YamlNode at = spec.child("at");
        l.point = point(at);
        if (fm().point(l.point).body != body)
          at.fail("point '" + at.text() + "' is not on body '" + body_node.text() + "'");
      } else {
        l.body = body;
      }
      if (const auto axes = spec.optional("axes"))
        l.in_body_axes = axes->choice<bool>({{"ground", false}, {"body", true}});
      const LoadHistory history = read_history(spec, force ? "N" : "Nm");
      l.value = [history](double t) { return history(t); };
      at_entry(spec, [&] { fm().add_known_load(l); });
    }
  }

  // A surface of a surface_contact: a height field in the body's axes from its origin (the
  // description's convention), moved to the engine's (from the mass centre): the polynomial
  // re-expanded about the mass centre, g(u, v) = f(u + d_u, v + d_v) - d_h.
  dynamics::HeightPatch read_surface(const YamlNode& spec) {
    dynamics::HeightPatch patch;
    patch.body = b.body(spec.child("body"));
    const auto axis = [&](const char* key, int fallback) {
      if (!spec.has(key)) return fallback;
      return spec.child(key).choice<int>({{"x", 0}, {"y", 1}, {"z", 2}});
    };
    const int h = axis("height_axis", 1), u = axis("u_axis", 0), v = axis("v_axis", 2);
    const double outward = spec.child("outward").choice<double>({{"1", 1.0}, {"-1", -1.0}});
    const Eigen::Vector3d d = b.from_origin_to_mass_centre(patch.body);
    const bool sphere = spec.has("sphere");
    if (sphere == spec.has("coefficients_m"))
      spec.fail("give one of 'coefficients_m' (a polynomial) and 'sphere' (a cap)");
    std::vector<double> coefficients = {0.0};
    if (!sphere) {
      coefficients.clear();
      for (const YamlNode& item : spec.child("coefficients_m").items())
        coefficients.push_back(b.number(item));
    }
    try {
      patch.polynomial =
          forces::polynomial_surface(coefficients, h, u, v, outward, 1.0, spec.where() + "surface");
    } catch (const InputError& e) {
      spec.fail(e.what());
    }
    if (sphere) {
      const YamlNode cap = spec.child("sphere");
      patch.sphere_cap = true;
      patch.cap_centre = b.vector3(cap.child("centre_m")) - d;
      patch.cap_radius = b.positive(cap.child("radius_m"));
      return patch;
    }
    forces::PolynomialSurface& s = patch.polynomial;
    const auto binomial = [](int n, int k) {
      double c = 1.0;
      for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
      return c;
    };
    auto shifted = s.a;
    for (auto& row : shifted) row.fill(0.0);
    for (int p = 0; p <= s.degree; ++p)
      for (int q = 0; p + q <= s.degree; ++q)
        for (int i = 0; i <= p; ++i)
          for (int j = 0; j <= q; ++j)
            shifted[i][j] += s.a[p][q] * binomial(p, i) * binomial(q, j) * std::pow(d[u], p - i) *
                             std::pow(d[v], q - j);
    shifted[0][0] -= d[h];
    s.a = shifted;
    return patch;
  }

  // The contact coordinates (u_a, v_a, u_b, v_b) where the surfaces touch at q0 (Gauss-Newton on
  // the five geometric rows, from (0, 0, 0, 0)); the pose must make them hold to 1e-9 m.
  void solve_contact_coordinates(const YamlNode& spec, int constraint) {
    const dynamics::Constraint& c = out.model.constraints()[static_cast<std::size_t>(constraint)];
    dynamics::Kinematics<double> k;
    dynamics::body_kinematics<double>(out.model, out.q0, out.qd0,
                                      Vector(Vector::Zero(out.q0.size())), k);
    Vector x = Vector::Zero(out.model.algebraic_count());
    const auto rows = [&](const Vector& at) {
      dynamics::PatchPoint<double> a, bb;
      dynamics::surface_contact(c, k, at, a, bb);
      Eigen::Matrix<double, 5, 1> r;
      r << a.point - bb.point, a.normal.dot(bb.tangent_u), a.normal.dot(bb.tangent_v);
      return r;
    };
    for (int iteration = 0; iteration < 50; ++iteration) {
      const Eigen::Matrix<double, 5, 1> r = rows(x);
      Eigen::Matrix<double, 5, 4> jacobian;
      for (int j = 0; j < 4; ++j) {
        Vector plus = x, minus = x;
        plus[c.first_algebraic + 1 + j] += 1e-7;
        minus[c.first_algebraic + 1 + j] -= 1e-7;
        jacobian.col(j) = (rows(plus) - rows(minus)) / 2e-7;
      }
      const Eigen::Vector4d step = jacobian.colPivHouseholderQr().solve(-r);
      if (!step.allFinite()) break;
      x.segment<4>(c.first_algebraic + 1) += step;
      if (step.norm() < 1e-14) break;
    }
    const double residual = rows(x).norm();
    if (!(residual <= 1e-9))
      spec.fail("the initial pose does not put the surfaces in contact (residual " +
                format_significant(residual, 3) +
                " m of the contact equations): set the joints' 'initial' so they touch");
    out.algebraic0.segment<4>(c.first_algebraic + 1) = x.segment<4>(c.first_algebraic + 1);
  }

  std::vector<YamlNode> read_constraints(const YamlNode& root) {
    std::vector<YamlNode> specs;
    const auto constraints = root.optional("constraints");
    if (!constraints) return specs;
    for (const YamlNode& spec : constraints->items()) {
      dynamics::Constraint c;
      c.name = spec.text("name");
      c.kind = spec.choice<dynamics::ConstraintKind>(
          "type", {{"point_on_plane", dynamics::ConstraintKind::PointOnPlane},
                   {"point_on_sphere", dynamics::ConstraintKind::PointOnSphere},
                   {"surface_contact", dynamics::ConstraintKind::SurfaceContact}});
      if (c.kind == dynamics::ConstraintKind::SurfaceContact) {
        c.surface_a = read_surface(spec.child("surface_a"));
        c.surface_b = read_surface(spec.child("surface_b"));
        at_entry(spec, [&] { return fm().add_constraint(c); });
        specs.push_back(spec);
        continue;
      }
      const YamlNode point_node = spec.child("point");
      c.point = point(point_node);
      if (fm().point(c.point).body == kGround)
        point_node.fail("point '" + point_node.text() + "' is on ground; name a moving body's");
      if (c.kind == dynamics::ConstraintKind::PointOnPlane) {
        const Eigen::Vector3d normal = b.vector3(spec.child("normal"));
        if (!(normal.norm() > 0.0) || !std::isfinite(normal.norm()))
          spec.child("normal").fail("the normal must be finite and not zero");
        c.normal = normal.normalized();
        c.centre =
            spec.has("through_m") ? b.vector3(spec.child("through_m")) : Eigen::Vector3d::Zero();
      } else {
        c.centre = b.vector3(spec.child("centre_m"));
        c.radius = b.positive(spec.child("radius_m"));
      }
      at_entry(spec, [&] { return fm().add_constraint(c); });
      specs.push_back(spec);
    }
    return specs;
  }

  void read_simulation(const YamlNode& root) {
    dynamics::SimulationSettings& s = out.simulation;
    const auto spec = root.optional("simulation");
    if (!spec) return;
    if (const auto i = spec->optional("integrator"))
      s.integrator = i->choice<dynamics::Integrator>(
          {{"newmark", dynamics::Integrator::Newmark},
           {"generalized-alpha", dynamics::Integrator::GeneralizedAlpha}});
    if (spec->has("rho_infinity")) s.rho_infinity = b.number(spec->child("rho_infinity"));
    if (spec->has("dt_s")) s.dt_s = b.positive(spec->child("dt_s"));
    if (spec->has("duration_s")) s.duration_s = b.positive(spec->child("duration_s"));
    if (spec->has("increment_tolerance"))
      s.increment_tolerance = b.positive(spec->child("increment_tolerance"));
    if (spec->has("max_halvings")) s.max_halvings = static_cast<int>(spec->integer("max_halvings"));
    try {
      dynamics::validate(s);
    } catch (const std::invalid_argument& e) {
      spec->fail(e.what());
    }
  }

  // L0 = L(initial pose) / ratio for the bundles that ask for it.
  void add_ligaments(std::vector<LigamentBundle> bundles) {
    dynamics::Kinematics<double> k;
    dynamics::body_kinematics<double>(out.model, out.q0, out.qd0,
                                      Vector(Vector::Zero(out.q0.size())), k);
    const auto position = [&](PointId id) {
      const dynamics::ForwardPoint& p = out.model.point(id);
      if (p.body == kGround) return Eigen::Vector3d(p.position);
      return Eigen::Vector3d(k[p.body.index].position + k[p.body.index].rotation * p.position);
    };
    for (LigamentBundle& l : bundles) {
      dynamics::PointLigament pl;
      pl.name = l.name;
      pl.a = forward_point.at(static_cast<std::size_t>(l.first_point.index));
      pl.b = forward_point.at(static_cast<std::size_t>(l.second_point.index));
      if (l.reference_length_ratio > 0.0) {
        l.reference_length_m = (position(pl.b) - position(pl.a)).norm() / l.reference_length_ratio;
        if (!(l.reference_length_m > 0.0))
          throw InputError(location(out.source, 0, "ligaments") + "bundle '" + l.name +
                           "': its attachments coincide in the initial pose (no reference "
                           "length)");
        set_law_reference(l);
      }
      pl.law = l.law;
      try {
        fm().add_ligament(pl);
      } catch (const std::invalid_argument& e) {
        throw InputError(location(out.source, 0, "ligaments") + e.what());
      }
    }
  }

  void check_initial_state(const std::vector<YamlNode>& specs) {
    if (specs.empty()) return;
    out.algebraic0 = Vector::Zero(out.model.algebraic_count());
    dynamics::Kinematics<double> k;
    dynamics::body_kinematics<double>(out.model, out.q0, out.qd0,
                                      Vector(Vector::Zero(out.q0.size())), k);
    for (std::size_t i = 0; i < specs.size(); ++i) {
      const dynamics::Constraint& c = out.model.constraints()[i];
      if (c.kind == dynamics::ConstraintKind::SurfaceContact) {
        solve_contact_coordinates(specs[i], static_cast<int>(i));
        continue;
      }
      Eigen::Vector3d normal;
      const double phi = dynamics::constraint_value(out.model, k, c, normal);
      const double rate = normal.dot(dynamics::point_velocity(out.model, k, c.point));
      if (!(std::abs(phi) <= 1e-9))
        specs[i].fail("the initial coordinates violate the constraint by " +
                      format_significant(phi, 3) +
                      " m (joints' 'initial' must put the point on its surface)");
      if (!(std::abs(rate) <= 1e-9))
        specs[i].fail("the initial rates move the point off its surface at " +
                      format_significant(rate, 3) + " m/s");
    }
  }
};

}  // namespace

ForwardDescription compile_forward_model(const std::string& description_path,
                                         const CompileOptions& options) {
  Model scratch;  // bodies, points and bundles as the inverse side reads them
  const OpenedDescription opened = open_description(description_path, options, scratch);
  const YamlNode root = opened.root();
  for (const char* key : kInverseOnlySections) root.has(key);  // read by `jointload kane`
  ForwardDescription out;
  out.name = scratch.name;
  out.title = scratch.title;
  out.source = scratch.source;
  out.files = scratch.files;
  Builder b(scratch, opened.parameters, options);
  if (const auto g = root.optional("gravity_m_s2")) out.model.set_gravity(b.vector3(*g));
  read_bodies(root, b);
  read_points(root, b);
  std::vector<LigamentBundle> bundles;
  if (const auto spec = root.optional("ligaments")) bundles = read_ligament_bundles(*spec, b);

  Compiler c{b, out, {}};
  const kane::Model& k = scratch.kane;
  for (int i = 0; i < k.body_count(); ++i) {
    const kane::Body& body = k.body(kane::BodyId{i});
    at_entry(root.child("bodies"),
             [&] { return out.model.add_body(body.name, body.mass, body.central_inertia); });
  }
  for (int i = 0; i < k.point_count(); ++i) {
    const kane::Point& p = k.point(kane::PointId{i});
    c.forward_point.push_back(out.model.add_point(p.name, p.body, p.position));
  }
  const YamlNode joints = root.child("joints");
  for (const auto& [name, spec] : joints.entries()) c.read_joint(name, spec);
  for (const dynamics::ForwardBody& body : out.model.bodies())
    if (body.joint < 0) joints.fail("body '" + body.name + "' has no joint");
  c.read_springs(root);
  c.read_coordinate_springs(root);
  c.read_applied_loads(root);
  const std::vector<YamlNode> constraint_specs = c.read_constraints(root);
  c.read_simulation(root);
  opened.check_unknown_keys();
  c.add_ligaments(std::move(bundles));
  c.check_initial_state(constraint_specs);
  return out;
}

}  // namespace jointload::model
