#include "forces/contact_geometry.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "forces/parameter_check.hpp"

namespace jointload::forces {

PolynomialSurface polynomial_surface(const std::vector<double>& coefficients, int height_axis,
                                     int u_axis, int v_axis, double outward, double metres_per_unit,
                                     const std::string& what) {
  PolynomialSurface s;
  int degree = 0;
  while ((degree + 1) * (degree + 2) / 2 < static_cast<int>(coefficients.size())) ++degree;
  if (coefficients.empty() ||
      (degree + 1) * (degree + 2) / 2 != static_cast<int>(coefficients.size()))
    throw InputError(what + ": " + std::to_string(coefficients.size()) +
                     " coefficients is no (n+1)(n+2)/2 of a complete bivariate polynomial");
  if (degree > kMaxSurfaceDegree)
    throw InputError(what + ": degree " + std::to_string(degree) + " is above the maximum " +
                     std::to_string(kMaxSurfaceDegree));
  const bool axes_ok = height_axis >= 0 && height_axis < 3 && u_axis >= 0 && u_axis < 3 &&
                       v_axis >= 0 && v_axis < 3 && height_axis != u_axis &&
                       height_axis != v_axis && u_axis != v_axis;
  if (!axes_ok)
    throw InputError(what + ": height, u and v axes (" + std::to_string(height_axis) + ", " +
                     std::to_string(u_axis) + ", " + std::to_string(v_axis) +
                     ") must be 0, 1, 2 in some order");
  if (outward != 1.0 && outward != -1.0)
    throw InputError(location(what, 0, "outward") + std::to_string(outward) + " must be +1 or -1");
  detail::require_positive(what, "metres_per_unit", metres_per_unit);
  s.degree = degree;
  s.height_axis = height_axis;
  s.u_axis = u_axis;
  s.v_axis = v_axis;
  s.outward = outward;
  std::size_t index = 0;
  for (int p = 0; p <= degree; ++p) {
    for (int q = 0; p + q <= degree; ++q, ++index) {
      const double c = coefficients[index];
      if (!std::isfinite(c)) {
        std::ostringstream name;
        name << "a" << p << q;
        detail::require_finite(what, name.str().c_str(), c);
      }
      s.a[p][q] = c * std::pow(metres_per_unit, 1 - p - q);
    }
  }
  return s;
}

const char* surface_name(const Surface& surface) {
  switch (surface.index()) {
    case 0:
      return std::get<SphereSurface>(surface).side == Side::kSolid ? "sphere" : "spherical cavity";
    case 1:
      return "plane";
    case 2:
      return std::get<CylinderSurface>(surface).side == Side::kSolid ? "cylinder"
                                                                     : "cylindrical cavity";
    default:
      return "polynomial surface";
  }
}

namespace {

void validate_surface(const Surface& surface, const std::string& what) {
  if (const auto* s = std::get_if<SphereSurface>(&surface)) {
    detail::require_positive(what, "radius", s->radius);
    for (int i = 0; i < 3; ++i) detail::require_finite(what, "center", s->center[i]);
  } else if (const auto* p = std::get_if<PlaneSurface>(&surface)) {
    for (int i = 0; i < 3; ++i) detail::require_finite(what, "point", p->point[i]);
    if (!(std::abs(p->normal.norm() - 1.0) < 1e-9))
      throw InputError(location(what, 0, "normal") + "must be a unit vector");
  } else if (const auto* c = std::get_if<CylinderSurface>(&surface)) {
    detail::require_positive(what, "radius", c->radius);
    for (int i = 0; i < 3; ++i) detail::require_finite(what, "point", c->point[i]);
    if (!(std::abs(c->axis.norm() - 1.0) < 1e-9))
      throw InputError(location(what, 0, "axis") + "must be a unit vector");
  } else {
    const auto& poly = std::get<PolynomialSurface>(surface);
    if (!(poly.u_min < poly.u_max) || !(poly.v_min < poly.v_max))
      throw InputError(what + ": empty patch (u or v bounds not increasing)");
  }
}

bool is_cavity(const Surface& s) {
  if (const auto* sphere = std::get_if<SphereSurface>(&s)) return sphere->side == Side::kCavity;
  if (const auto* cylinder = std::get_if<CylinderSurface>(&s))
    return cylinder->side == Side::kCavity;
  return false;
}

bool supported(const Surface& a, const Surface& b) {
  const bool a_poly = std::holds_alternative<PolynomialSurface>(a);
  const bool b_poly = std::holds_alternative<PolynomialSurface>(b);
  if (a_poly || b_poly) return true;
  if (is_cavity(a) && is_cavity(b)) return false;
  const auto* sa = std::get_if<SphereSurface>(&a);
  const auto* sb = std::get_if<SphereSurface>(&b);
  if (sa && sb) return true;
  // A spherical cavity around a plane or an infinite cylinder overlaps without bound.
  if (sa) return sa->side == Side::kSolid;
  if (sb) return sb->side == Side::kSolid;
  return false;
}

}  // namespace

PolynomialSurface moved_surface(const PolynomialSurface& s, const Eigen::Vector3d& offset) {
  const double du = offset[s.u_axis], dv = offset[s.v_axis];
  const auto binomial = [](int n, int k) {
    double c = 1.0;
    for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
    return c;
  };
  PolynomialSurface out = s;
  out.a = {};
  for (int p = 0; p <= s.degree; ++p)
    for (int q = 0; p + q <= s.degree; ++q)
      for (int i = 0; i <= p; ++i)
        for (int j = 0; j <= q; ++j)
          out.a[i][j] += s.a[p][q] * binomial(p, i) * std::pow(-du, p - i) * binomial(q, j) *
                         std::pow(-dv, q - j);
  out.a[0][0] += offset[s.height_axis];
  out.u_min += du;
  out.u_max += du;
  out.v_min += dv;
  out.v_max += dv;
  return out;
}

ContactPairModel make_contact_pair(const Surface& a, const Surface& b, const std::string& what,
                                   const ContactSolveOptions& options) {
  validate_surface(a, what + ": surface A (" + surface_name(a) + ")");
  validate_surface(b, what + ": surface B (" + surface_name(b) + ")");
  if (!supported(a, b))
    throw InputError(what + ": " + surface_name(a) + " vs " + surface_name(b) +
                     " has no single deepest point (line, face or unbounded contact); use "
                     "triangle meshes for it");
  detail::require_positive(what, "max_step_m", options.max_step_m);
  detail::require_positive(what, "tolerance_m", options.tolerance_m);
  if (options.max_iterations < 1)
    throw InputError(location(what, 0, "max_iterations") + "must be >= 1");
  return ContactPairModel{a, b, options};
}

const char* describe(ContactStatus status) {
  switch (status) {
    case ContactStatus::kOk:
      return "ok";
    case ContactStatus::kOutsideDomain:
      return "the contact point lies outside the polynomial patch";
    case ContactStatus::kWrongSide:
      return "the surfaces' outward normals are not opposed (overlap beyond the centre of "
             "curvature, or the far side)";
    case ContactStatus::kNotConverged:
      return "the contact-point Newton iteration did not converge";
    case ContactStatus::kDegenerate:
      return "the contact direction is undefined (concentric or on an axis) or the Newton "
             "matrix is singular";
    case ContactStatus::kUnsupported:
      return "this surface pair has no single deepest point";
  }
  return "?";
}

}  // namespace jointload::forces
