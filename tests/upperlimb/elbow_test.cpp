// Rahman's elbow (upperlimb/): the bundled description reads and builds for every specimen, bad
// input is named, and the tester protocol keeps the energy books.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "dynamics/forward_dynamics.hpp"
#include "upperlimb/elbow_description.hpp"
#include "upperlimb/elbow_model.hpp"
#include "upperlimb/elbow_run.hpp"

namespace jointload::upperlimb {
namespace {

std::string bundled() {
  return std::string(JOINTLOAD_SOURCE_DIR) + "/data/models/elbow_rahman2013.yaml";
}

TEST(ElbowDescription, BundledFileReadsWithTable33) {
  const ElbowDescription d = read_elbow_description(bundled());
  EXPECT_EQ(d.ligaments.size(), 14u);
  EXPECT_EQ(d.springs.size(), 7u);
  ASSERT_TRUE(d.ligaments[0].zero_load_length.has_value());
  EXPECT_DOUBLE_EQ((*d.ligaments[0].zero_load_length)[1], 36.4e-3);
  EXPECT_DOUBLE_EQ(d.ligaments[3].alpha_N_per_m, 24.1e3);
  EXPECT_DOUBLE_EQ(d.triceps.stiffness_N_per_m, 200.0);
  EXPECT_NEAR(d.specimens[1].initial_flexion, 91.0 * M_PI / 180.0, 1e-12);
}

TEST(ElbowDescription, UnknownKeyIsAnErrorNamingIt) {
  std::ifstream in(bundled());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "toe_strain: 0.03", to = "toe_strian: 0.03";
  text.replace(text.find(from), from.size(), to);
  const auto path = std::filesystem::temp_directory_path() / "elbow_typo.yaml";
  std::ofstream(path) << text;
  try {
    read_elbow_description(path.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("toe_strian"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

std::string bundled_with(const std::string& from, const std::string& to, const std::string& name) {
  std::ifstream in(bundled());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(ElbowModel, LuclWrapsOverTheRadialHeadEllipsoidOrACylinder) {
  // The bundled LUCL wraps over an ellipsoid on the radius; the same file with a 13.9 mm cylinder
  // round the radius axis instead (an infinite cylinder must leave the attachments, 14.0-14.4 mm
  // from the axis, outside). Both wrap at the start: the tensions exceed the straight bundle's, by
  // different amounts.
  const ElbowDescription d = read_elbow_description(bundled());
  const std::string ellipsoid =
      "wrap_ellipsoid: {body: radius, centre_mm: [-8, 0, 0], radii_mm: "
      "[12, 13.5, 14.5]}";
  const std::string cylinder_file = bundled_with(
      ellipsoid,
      "wrap_cylinder: {body: radius, point_mm: [0, 0, 0], axis: [1, 0, 0], radius_mm: 13.9, "
      "direction: 0}",
      "elbow_cylinder.yaml");
  const ElbowDescription dc = read_elbow_description(cylinder_file);
  std::filesystem::remove(cylinder_file);
  ASSERT_EQ(d.ligaments[0].wrap->shape, WrapShape::kEllipsoid);
  ASSERT_EQ(dc.ligaments[0].wrap->shape, WrapShape::kCylinder);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kElbowCoordinates);
  const auto tension = [&](const ElbowDescription& desc, bool wrapping) {
    ElbowVariant v;
    v.wrapping = wrapping;
    const ElbowModel m = build_elbow_model(desc, 1, v);
    return dynamics::element_loads(m.model, zero, zero, 0.0);
  };
  const auto straight = tension(d, false), over_ellipsoid = tension(d, true),
             over_cylinder = tension(dc, true);
  const ElbowModel m = build_elbow_model(d, 1, {});
  int lucl = 0;
  for (std::size_t i = 0; i < m.elements.size(); ++i) {
    if (m.elements[i].name.find("LUCL") == std::string::npos) continue;
    ++lucl;
    EXPECT_GT(over_ellipsoid[i].magnitude_N, straight[i].magnitude_N + 0.05) << m.elements[i].name;
    EXPECT_GT(over_cylinder[i].magnitude_N, straight[i].magnitude_N + 1e-4) << m.elements[i].name;
    EXPECT_GT(std::abs(over_cylinder[i].magnitude_N - over_ellipsoid[i].magnitude_N), 1e-3)
        << m.elements[i].name;
    std::printf(
        "%s: tension straight %.4f N, over the ellipsoid %.4f N, over the cylinder %.4f N\n",
        m.elements[i].name.c_str(), straight[i].magnitude_N, over_ellipsoid[i].magnitude_N,
        over_cylinder[i].magnitude_N);
  }
  EXPECT_EQ(lucl, 3);
  // One obstacle per bundle.
  const std::string both = bundled_with(
      ellipsoid,
      ellipsoid +
          ", wrap_cylinder: {body: radius, point_mm: [0, 0, 0], axis: [1, 0, 0], radius_mm: 13.9, "
          "direction: 0}",
      "elbow_both.yaml");
  EXPECT_THROW(read_elbow_description(both), InputError);
  std::filesystem::remove(both);
}

TEST(ElbowModel, MeshCapitellumMatchesItsSphereFit) {
  // The bundled reconstructed capitellum mesh (data/meshes, a 10 mm icosphere) in place of the
  // humeroradial ball: the radial fovea is concentric with the capitellum at the start, so moving
  // the radius by |o| presses the cartilage pair |o| - clearance deep and the bone pair |o| -
  // clearance - 2 x thickness. The mesh pair's force must be the analytic pair's at a depth at
  // most 2 |o| (1 - cos 4.73 deg) shallower (the icosphere's largest edge angle; the bound of
  // tests/dynamics/mesh_contact_element_test.cpp), and never deeper.
  const std::string sphere = "ball: {body: humerus, centre_mm: [0, 0, 0], radius_mm: 10.0}";
  const std::string mesh_file = bundled_with(
      "      " + sphere,
      "      ball: {body: humerus, centre_mm: [0, 0, 0], radius_mm: 10.0, shape: mesh, file: " +
          std::string(JOINTLOAD_SOURCE_DIR) + "/data/meshes/capitellum_sphere_fit_r10mm.stl}",
      "elbow_mesh.yaml");
  const ElbowDescription d = read_elbow_description(bundled());
  const ElbowDescription dm = read_elbow_description(mesh_file);
  std::filesystem::remove(mesh_file);
  const ElbowModel analytic = build_elbow_model(d, 1, {});
  const ElbowModel meshed = build_elbow_model(dm, 1, {});
  int compared = 0;
  for (double push : {0.0004, 0.0024}) {  // m: the cartilage pair, then also the bone pair
    Eigen::VectorXd q = Eigen::VectorXd::Zero(kElbowCoordinates);
    q.segment<3>(5) = push * Eigen::Vector3d(0.6, -0.48, 0.64);  // the radius's translation
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kElbowCoordinates);
    const auto exact = dynamics::element_loads(analytic.model, q, zero, 0.0);
    const auto faceted = dynamics::element_loads(meshed.model, q, zero, 0.0);
    for (std::size_t i = 0; i < analytic.elements.size(); ++i) {
      const std::string& name = analytic.elements[i].name;
      if (name.rfind("humeroradial", 0) != 0) {
        EXPECT_NEAR(faceted[i].magnitude_N, exact[i].magnitude_N, 1e-12) << name;  // unchanged
        continue;
      }
      const bool bone = analytic.elements[i].role == ElementRole::kBoneContact;
      const double depth = push - 0.0001 - (bone ? 0.002 : 0.0);
      if (depth <= 0.0) {
        EXPECT_EQ(faceted[i].magnitude_N, 0.0) << name;
        continue;
      }
      const double band = 2.0 * push * (1.0 - std::cos(4.73 * M_PI / 180.0));
      const double k = bone ? 500e3 * std::pow(1e3, 0.5) : 200e3 * std::pow(1e3, 0.5);
      ASSERT_NEAR(exact[i].magnitude_N, k * std::pow(depth, 1.5), 1e-9 * exact[i].magnitude_N)
          << name << " (the analytic pair: Table 3.5's law)";
      EXPECT_LE(faceted[i].magnitude_N, exact[i].magnitude_N * (1.0 + 1e-9)) << name;
      EXPECT_GE(faceted[i].magnitude_N, k * std::pow(depth - band, 1.5)) << name;
      std::printf("%s, radius moved %.1f mm: analytic %.4f N, mesh %.4f N\n", name.c_str(),
                  push * 1e3, exact[i].magnitude_N, faceted[i].magnitude_N);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3);  // cartilage twice, bone once
  // A missing mesh file is named.
  const std::string missing = bundled_with(
      "      " + sphere,
      "      ball: {body: humerus, centre_mm: [0, 0, 0], radius_mm: 10.0, shape: mesh, file: "
      "no_such_capitellum.stl}",
      "elbow_missing_mesh.yaml");
  try {
    read_elbow_description(missing);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_capitellum.stl"), std::string::npos) << e.what();
  }
  std::filesystem::remove(missing);
}

TEST(ElbowModel, PolynomialFoveaMatchesTheSphericalSocketAtItsApex) {
  // The radial fovea as Engin's kind of surface: the osculating paraboloid of the bundled
  // spherical socket (R = 10.1 mm about the radial head centre), x = -R + (y^2 + z^2) / (2 R) in
  // the radius frame, bone at x < f. Pushing the radius along its own axis towards the capitellum
  // by s, both surfaces are first touched at their common apex: the cartilage pair is s - 0.1 mm
  // deep and the bone pair (field moved 1 mm into the bone; sphere 11.1 mm vs ball 9 mm) s -
  // 2.1 mm, for the paraboloid and the sphere alike, with Table 3.5's law.
  const double r = 10.1;
  const std::string sphere =
      "cavity: {body: radius, shape: sphere, centre_mm: [0, 0, 0], clearance_mm: 0.1}";
  const std::string patch =
      "cavity: {body: radius, shape: polynomial, units: mm, height_axis: 0, u_axis: 1, v_axis: 2, "
      "outward: 1, coefficients: [" +
      std::to_string(-r) + ", 0, " + std::to_string(0.5 / r) + ", 0, 0, " +
      std::to_string(0.5 / r) + "], height_offset_mm: 0, u_range_mm: [-6, 6], v_range_mm: [-6, 6]}";
  const std::string file = bundled_with(sphere, patch, "elbow_polynomial.yaml");
  const ElbowDescription d = read_elbow_description(bundled());
  const ElbowDescription dp = read_elbow_description(file);
  std::filesystem::remove(file);
  ASSERT_EQ(dp.articulations[2].cavity_shape, CavityShape::kPolynomial);
  const ElbowModel analytic = build_elbow_model(d, 1, {});
  const ElbowModel fitted = build_elbow_model(dp, 1, {});
  // The radius's free joint translates in the joint's frame, the radius's axes at the start
  // (elbow_model.cpp: parent_orientation): its X axis is the radius axis.
  const Eigen::Vector3d radius_axis = Eigen::Vector3d::UnitX();
  int compared = 0;
  for (double push : {0.0004, 0.0024}) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(kElbowCoordinates);
    q.segment<3>(5) = push * radius_axis;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kElbowCoordinates);
    const auto exact = dynamics::element_loads(analytic.model, q, zero, 0.0);
    const auto field = dynamics::element_loads(fitted.model, q, zero, 0.0);
    for (std::size_t i = 0; i < analytic.elements.size(); ++i) {
      const std::string& name = analytic.elements[i].name;
      if (name.rfind("humeroradial", 0) != 0) continue;
      const bool bone = analytic.elements[i].role == ElementRole::kBoneContact;
      const double depth = push - 0.0001 - (bone ? 0.002 : 0.0);
      const double k = (bone ? 500e3 : 200e3) * std::sqrt(1e3);
      if (depth <= 0.0) {
        EXPECT_EQ(field[i].magnitude_N, 0.0) << name;
        continue;
      }
      EXPECT_NEAR(exact[i].magnitude_N, k * std::pow(depth, 1.5), 1e-6 * exact[i].magnitude_N)
          << name;
      EXPECT_NEAR(field[i].magnitude_N, k * std::pow(depth, 1.5), 1e-6 * exact[i].magnitude_N)
          << name;
      std::printf("%s, radius pushed %.1f mm along its axis: sphere %.4f N, paraboloid %.4f N\n",
                  name.c_str(), push * 1e3, exact[i].magnitude_N, field[i].magnitude_N);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3);
}

TEST(ElbowModel, PlacementGivesTheReferenceStrainAtTheStart) {
  const ElbowDescription d = read_elbow_description(bundled());
  for (int specimen : {1, 2, 3}) {
    const ElbowModel m = build_elbow_model(d, specimen, {});
    EXPECT_EQ(m.model.coordinate_count(), kElbowCoordinates);
    EXPECT_EQ(m.model.algebraic_count(), kElbowAlgebraic);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kElbowCoordinates);
    const auto loads = dynamics::element_loads(m.model, zero, zero, 0.0);
    for (std::size_t i = 0; i < loads.size(); ++i) {
      if (m.elements[i].role != ElementRole::kLigament) continue;
      EXPECT_GT(loads[i].magnitude_N, 0.0) << m.elements[i].name;
      const std::string& name = m.elements[i].name;
      if (name.find("LUCL") != std::string::npos || name.rfind("AL", 0) == 0) continue;  // wrapped
      // Straight bundles at rest: toe region at eps = 0.02, F = k eps^2 / (4 eps_l), k = alpha L0.
      const double l0 = m.elements[i].zero_load_length_m;
      double alpha = 0.0;
      for (const LigamentData& l : d.ligaments)
        if (l.name == name) alpha = l.alpha_N_per_m;
      EXPECT_NEAR(loads[i].magnitude_N, alpha * l0 * 0.02 * 0.02 / (4.0 * 0.03), 1e-9) << name;
    }
  }
  EXPECT_THROW(build_elbow_model(d, 4, {}), InputError);
}

TEST(ElbowRun, ProtocolKeepsTheEnergyBooks) {
  const ElbowDescription d = read_elbow_description(bundled());
  const ElbowModel m = build_elbow_model(d, 1, {});
  const ElbowRun run = run_elbow_protocol(m);
  ASSERT_FALSE(run.samples.empty());
  double fmin = 1e9, fmax = -1e9, tmax = 0.0;
  for (const auto& s : run.samples) {
    fmin = std::min(fmin, s.ulna_angles[2]);
    fmax = std::max(fmax, s.ulna_angles[2]);
    tmax = std::max(tmax, s.element_N[run.triceps_element]);
  }
  std::printf(
      "specimen 1: flexion %.2f..%.2f deg, triceps peak %.3f N, books worst %.3e J of %.3e J, %d "
      "steps %d iterations\n",
      fmin * 180 / M_PI, fmax * 180 / M_PI, tmax, run.worst_books_error_J, run.ram_throughput_J,
      run.steps, run.newton_iterations);
  EXPECT_LT(run.worst_books_error_J, 0.005 * run.ram_throughput_J);
  EXPECT_GT(fmax - fmin, 5.0 * M_PI / 180.0);  // the rams flex the elbow
}

}  // namespace
}  // namespace jointload::upperlimb
