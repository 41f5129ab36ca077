#include "upperlimb/elbow_description.hpp"

#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "common/yaml_reader.hpp"

namespace jointload::upperlimb {

const char* to_string(ElbowBody body) {
  switch (body) {
    case ElbowBody::kHumerus:
      return "humerus";
    case ElbowBody::kUlna:
      return "ulna";
    case ElbowBody::kRadius:
      return "radius";
  }
  return "?";
}

namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;

ElbowBody read_body(const YamlNode& node) {
  return node.choice<ElbowBody>({{"humerus", ElbowBody::kHumerus},
                                 {"ulna", ElbowBody::kUlna},
                                 {"radius", ElbowBody::kRadius}});
}

Eigen::Vector3d millimetres(const YamlNode& node) { return node.vector3() * kMm; }

Eigen::Vector3d unit(const YamlNode& node) {
  const Eigen::Vector3d v = node.vector3();
  if (!(v.norm() > 0.0)) node.fail("expected a non-zero direction");
  return v.normalized();
}

BoneData read_bone(const YamlNode& node) {
  BoneData b;
  b.mass_kg = node.positive("mass_kg");
  b.mass_centre = millimetres(node.child("mass_centre_mm"));
  b.principal_inertia = node.vector3("principal_inertia_kg_m2");
  for (int i = 0; i < 3; ++i)
    if (!(b.principal_inertia[i] > 0.0))
      node.child("principal_inertia_kg_m2").fail("expected three positive moments of inertia");
  return b;
}

ContactLawData read_law(const YamlNode& node) {
  ContactLawData c;
  c.stiffness_N_per_mm_n = node.positive("stiffness_N_per_mm_n");
  c.exponent = node.positive("exponent");
  if (c.exponent < 1.0) node.child("exponent").fail("expected an exponent >= 1");
  c.max_damping_N_s_per_mm = node.non_negative("max_damping_N_s_per_mm");
  c.full_damping_depth_mm = node.positive("full_damping_depth_mm");
  return c;
}

std::vector<int> read_specimens(const YamlNode& node) {
  std::vector<int> out;
  for (double v : node.numbers()) {
    if (v != 1.0 && v != 2.0 && v != 3.0) node.fail("expected specimen numbers 1, 2 or 3");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

}  // namespace

ElbowDescription read_elbow_description(const std::string& path) {
  const YamlDocument doc = YamlDocument::load(path);
  const YamlNode root = doc.root();
  if (!root.is_map()) root.fail("expected a mapping at the top level");
  ElbowDescription d;
  d.source = path;
  root.text("reconstruction");  // required: says what the geometry was reconstructed from
  const YamlNode bones = root.child("bones");
  d.humerus = read_bone(bones.child("humerus"));
  d.ulna = read_bone(bones.child("ulna"));
  d.radius = read_bone(bones.child("radius"));

  const YamlNode extension = root.child("at_full_extension");
  d.ulna_origin_at_extension = millimetres(extension.child("ulna_origin_in_humerus_mm"));
  d.radius_origin_at_extension = millimetres(extension.child("radius_origin_in_humerus_mm"));
  const YamlNode tester = root.child("tester");
  d.humerus_hinge = millimetres(tester.child("humerus_hinge_mm"));
  d.ulna_universal_joint = millimetres(tester.child("ulna_universal_joint_mm"));
  d.ram_amplitude = tester.positive("ram_amplitude_mm") * kMm;
  d.rotation_amplitude = tester.non_negative("rotation_amplitude_deg") * kDeg;
  d.frequency_Hz = tester.positive("frequency_Hz");
  d.ramp_fraction = tester.positive("ramp_fraction_of_period");
  if (d.ramp_fraction > 1.0) tester.child("ramp_fraction_of_period").fail("expected <= 1");
  d.settle_s = tester.non_negative("settle_s");
  d.time_step_s = tester.positive("time_step_s");
  d.gravity = tester.non_negative("gravity_m_per_s2");

  const YamlNode ligament_law = root.child("ligament_law");
  d.ligament_reference_strain = ligament_law.non_negative("reference_strain");
  d.toe_strain = ligament_law.non_negative("toe_strain");
  if (const auto linear = ligament_law.optional("linear_variant_toe_strain"))
    d.linear_variant_toe_strain = ligament_law.non_negative("linear_variant_toe_strain");
  d.ligament_damping_N_s_per_m = ligament_law.non_negative("damping_N_s_per_mm") * 1e3;
  d.damping_ramp_strain = ligament_law.non_negative("damping_ramp_strain");

  const YamlNode contact = root.child("contact");
  d.cartilage_thickness = contact.non_negative("cartilage_thickness_mm") * kMm;
  d.cartilage_law = read_law(contact.child("cartilage"));
  d.bone_law = read_law(contact.child("bone"));
  for (const auto& [name, a] : contact.child("articulations").entries()) {
    Articulation art;
    art.name = name;
    const auto mesh_file = [&](const YamlNode& node) {
      std::filesystem::path file = node.text("file");
      if (file.is_relative()) file = std::filesystem::path(path).parent_path() / file;
      if (!std::filesystem::is_regular_file(file))
        node.child("file").fail("no such mesh file: " + file.string());
      return file.string();
    };
    const YamlNode ball = a.child("ball");
    art.ball_body = read_body(ball.child("body"));
    art.ball_centre = millimetres(ball.child("centre_mm"));
    art.ball_radius = ball.positive("radius_mm") * kMm;
    if (const auto shape = ball.optional("shape"))
      if (shape->choice<bool>({{"sphere", false}, {"mesh", true}}))
        art.ball_mesh_file = mesh_file(ball);
    const YamlNode cavity = a.child("cavity");
    art.cavity_body = read_body(cavity.child("body"));
    art.cavity_shape =
        cavity.choice<CavityShape>("shape", {{"sphere", CavityShape::kSphere},
                                             {"bore", CavityShape::kBore},
                                             {"mesh", CavityShape::kMesh},
                                             {"polynomial", CavityShape::kPolynomial}});
    if (art.cavity_shape == CavityShape::kMesh) {
      art.cavity_mesh_file = mesh_file(cavity);
    } else if (art.cavity_shape == CavityShape::kPolynomial) {
      const double unit_m =
          cavity.choice<double>("units", {{"cm", 0.01}, {"mm", 1e-3}, {"m", 1.0}});
      const auto axis = [&](const std::string& key) {
        const long i = cavity.integer(key);
        if (i < 0 || i > 2) cavity.child(key).fail("expected 0, 1 or 2 (body X, Y, Z)");
        return static_cast<int>(i);
      };
      const long outward = cavity.integer("outward");
      if (outward != 1 && outward != -1) cavity.child("outward").fail("expected +1 or -1");
      try {
        art.cavity_polynomial = forces::polynomial_surface(
            cavity.numbers("coefficients"), axis("height_axis"), axis("u_axis"), axis("v_axis"),
            static_cast<double>(outward), unit_m, "coefficients");
      } catch (const InputError& e) {
        cavity.child("coefficients").fail(e.what());
      }
      art.cavity_polynomial.a[0][0] += cavity.number("height_offset_mm") * kMm;
      const auto range = [&](const std::string& key, double& lo, double& hi) {
        if (const auto r = cavity.optional(key)) {
          const std::vector<double> v = r->numbers();
          if (v.size() != 2 || !(v[0] < v[1])) r->fail("expected [minimum, maximum]");
          lo = v[0] * kMm;
          hi = v[1] * kMm;
        }
      };
      range("u_range_mm", art.cavity_polynomial.u_min, art.cavity_polynomial.u_max);
      range("v_range_mm", art.cavity_polynomial.v_min, art.cavity_polynomial.v_max);
    } else {
      art.cavity_centre = millimetres(cavity.child("centre_mm"));
      if (art.cavity_shape == CavityShape::kBore) art.bore_axis = unit(cavity.child("axis"));
      art.clearance = cavity.positive("clearance_mm") * kMm;
    }
    if (art.cavity_body == art.ball_body) cavity.child("body").fail("ball and cavity on one bone");
    d.articulations.push_back(art);
  }

  for (const auto& [name, l] : root.child("ligaments").entries()) {
    LigamentData lig;
    lig.name = name;
    lig.origin_body = read_body(l.child("origin_body"));
    lig.origin = millimetres(l.child("origin_mm"));
    lig.insertion_body = read_body(l.child("insertion_body"));
    lig.insertion = millimetres(l.child("insertion_mm"));
    lig.alpha_N_per_m = l.positive("alpha_N_per_mm") * 1e3;
    if (const auto lengths = l.optional("zero_load_length_mm")) {
      const std::vector<double> v = lengths->numbers();
      if (v.size() != 3) lengths->fail("expected three lengths (specimens 1, 2, 3)");
      std::array<double, 3> a{};
      for (int i = 0; i < 3; ++i) {
        if (!(v[i] > 0.0)) lengths->fail("expected positive lengths");
        a[i] = v[i] * kMm;
      }
      lig.zero_load_length = a;
    }
    const auto cylinder = l.optional("wrap_cylinder");
    const auto ellipsoid = l.optional("wrap_ellipsoid");
    if (cylinder && ellipsoid)
      ellipsoid->fail("a bundle wraps over one obstacle: give wrap_cylinder or wrap_ellipsoid");
    if (ellipsoid) {
      WrapData wrap;
      wrap.shape = WrapShape::kEllipsoid;
      wrap.body = read_body(ellipsoid->child("body"));
      wrap.point = millimetres(ellipsoid->child("centre_mm"));
      wrap.radii = millimetres(ellipsoid->child("radii_mm"));
      if (!(wrap.radii.minCoeff() > 0.0))
        ellipsoid->child("radii_mm").fail("expected positive radii");
      lig.wrap = wrap;
    }
    if (const auto& w = cylinder) {
      WrapData wrap;
      wrap.body = read_body(w->child("body"));
      wrap.point = millimetres(w->child("point_mm"));
      wrap.axis = unit(w->child("axis"));
      wrap.radius = w->positive("radius_mm") * kMm;
      const long direction = w->integer("direction");
      if (direction < -1 || direction > 1) w->child("direction").fail("expected -1, 0 or 1");
      wrap.direction = static_cast<int>(direction);
      lig.wrap = wrap;
    }
    d.ligaments.push_back(lig);
  }

  const auto read_spring = [](const std::string& name, const YamlNode& s) {
    SpringData spring;
    spring.name = name;
    spring.a_body = read_body(s.child("a_body"));
    spring.a = millimetres(s.child("a_mm"));
    spring.b_body = read_body(s.child("b_body"));
    spring.b = millimetres(s.child("b_mm"));
    spring.stiffness_N_per_m = s.positive("stiffness_N_per_mm") * 1e3;
    spring.specimens = read_specimens(s.child("specimens"));
    if (spring.a_body == spring.b_body) s.child("b_body").fail("both ends on one bone");
    return spring;
  };
  for (const auto& [name, s] : root.child("springs").entries())
    d.springs.push_back(read_spring(name, s));
  const YamlNode triceps = root.child("triceps");
  d.triceps = read_spring("triceps", triceps);
  d.triceps_initial_tension_N = triceps.non_negative("initial_tension_N");

  const YamlNode specimens = root.child("specimens");
  for (int i = 0; i < 3; ++i) {
    const YamlNode s = specimens.child(std::to_string(i + 1));
    d.specimens[i].initial_flexion = s.number("initial_flexion_deg") * kDeg;
    const std::vector<double> range = s.numbers("flexion_range_deg");
    if (range.size() != 2 || !(range[0] < range[1]))
      s.child("flexion_range_deg").fail("expected [minimum, maximum]");
    d.specimens[i].flexion_min = range[0] * kDeg;
    d.specimens[i].flexion_max = range[1] * kDeg;
  }
  doc.check_unknown_keys();
  return d;
}

}  // namespace jointload::upperlimb
