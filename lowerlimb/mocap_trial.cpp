#include "lowerlimb/mocap_trial.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <Eigen/Geometry>

#include "common/error.hpp"
#include "common/output.hpp"
#include "kinematics_input/trial_conditioning.hpp"

namespace jointload::lowerlimb {
namespace {

// `value` with `significant` digits (messages and the terminal summary).
std::string digits(double value, int significant) { return format_significant(value, significant); }

using Eigen::Vector3d;

// Five-point central stencils (fourth order) at k = -2..2.
constexpr double kFirst[5] = {1.0 / 12.0, -8.0 / 12.0, 0.0, 8.0 / 12.0, -1.0 / 12.0};
constexpr double kSecond[5] = {-1.0 / 12.0, 16.0 / 12.0, -30.0 / 12.0, 16.0 / 12.0, -1.0 / 12.0};

Vector3d rotation_vector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

std::vector<std::string> subject_markers(const kin::MocapSubject& s) {
  std::vector<std::string> names = {s.pelvis.right_asis, s.pelvis.left_asis, s.pelvis.right_psis,
                                    s.pelvis.left_psis};
  for (const std::string& n : s.pelvis.cluster) names.push_back(n);
  const kin::LegMarkers& leg = s.leg(s.side);
  for (const auto* list : {&leg.thigh, &leg.shank, &leg.foot})
    for (const std::string& n : *list) names.push_back(n);
  return names;
}

// Required markers as the trial names them (Vicon prefixes resolved); absent ones keep their name
// so that the segment step reports them against the subject file.
std::vector<std::string> trial_names(const kin::MarkerTrajectories& m,
                                     const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& n : names) {
    const int i = kin::find_marker(m, n);
    if (i >= 0) out.push_back(m.names[static_cast<std::size_t>(i)]);
  }
  return out;
}

kin::FootMarkers foot_markers(const kin::MocapSubject& s, kin::Side side,
                              const kin::MarkerTrajectories& m) {
  kin::FootMarkers f;
  f.foot = kin::to_string(side);
  f.markers = trial_names(m, s.leg(side).foot);
  return f;
}

}  // namespace

bool differentiate_pose(const std::vector<kin::RigidTransform>& poses,
                        const std::vector<bool>& valid, int frame, double h, OriginMotion& out) {
  const int n = static_cast<int>(poses.size());
  if (frame < 2 || frame > n - 3) return false;
  for (int k = -2; k <= 2; ++k)
    if (!valid[static_cast<std::size_t>(frame + k)]) return false;
  const kin::RigidTransform& centre = poses[static_cast<std::size_t>(frame)];
  Vector3d v = Vector3d::Zero(), a = Vector3d::Zero(), w = Vector3d::Zero(),
           alpha = Vector3d::Zero();
  for (int k = -2; k <= 2; ++k) {
    const kin::RigidTransform& p = poses[static_cast<std::size_t>(frame + k)];
    const Vector3d phi =
        k == 0 ? Vector3d::Zero() : rotation_vector(centre.rotation.transpose() * p.rotation);
    v += kFirst[k + 2] * p.translation;
    a += kSecond[k + 2] * p.translation;
    w += kFirst[k + 2] * phi;
    alpha += kSecond[k + 2] * phi;
  }
  out.pose = centre;
  out.velocity = v / h;
  out.acceleration = a / (h * h);
  out.angular_velocity = centre.rotation * (w / h);
  out.angular_acceleration = centre.rotation * (alpha / (h * h));
  return true;
}

MocapTrialData prepare_mocap_trial(kin::MotionCaptureTrial trial, const kin::MocapSubject& subject,
                                   const MocapTrialOptions& options) {
  MocapTrialData out;
  out.source = trial.source;
  out.side = subject.side;
  out.mass_kg = subject.mass_kg;
  if (subject.vertical_axis) trial.vertical_axis = *subject.vertical_axis;
  out.vertical_axis = trial.vertical_axis;
  out.marker_rate_hz = trial.markers.rate_hz;

  // 1. Conditioning.
  kin::ConditioningOptions c;
  c.filter = options.filter;
  if (subject.max_gap_s) c.gaps.max_gap_s = *subject.max_gap_s;
  if (subject.marker_cutoff_hz) c.marker_cutoff_hz = *subject.marker_cutoff_hz;
  if (subject.force_cutoff_hz) c.plate_cutoff_hz = *subject.force_cutoff_hz;
  if (options.cutoff_hz) c.marker_cutoff_hz = c.plate_cutoff_hz = *options.cutoff_hz;
  if (subject.force_threshold_N) c.contact.threshold_N = *subject.force_threshold_N;
  if (options.threshold_N) c.contact.threshold_N = *options.threshold_N;
  const std::vector<std::string> required = trial_names(trial.markers, subject_markers(subject));
  const kin::ConditioningReport conditioning = kin::condition_trial(trial, c, required);
  out.marker_cutoff_hz = conditioning.marker_cutoff_hz;
  out.plate_cutoff_hz = conditioning.plate_cutoff_hz;
  if (options.filter)
    out.notes.push_back(
        "Filtering: zero-lag 4th-order Butterworth (2nd order forward and back), "
        "markers at " +
        format_number(conditioning.marker_cutoff_hz) + " Hz, force-plate channels at " +
        format_number(conditioning.plate_cutoff_hz) +
        " Hz (before the centre of pressure is formed); contact threshold " +
        format_number(c.contact.threshold_N) + " N.");
  else
    out.notes.push_back("Filtering: none (unfiltered markers and plates); contact threshold " +
                        format_number(c.contact.threshold_N) + " N.");

  // 2. Segment poses.
  const kin::SegmentKinematics kinematics =
      kin::estimate_segment_kinematics(trial.markers, subject);
  out.segment_model = kinematics.model;
  for (const std::string& note : kinematics.notes) out.notes.push_back(note);

  // 3. Which plates carry this foot.
  std::vector<kin::FootMarkers> feet = {foot_markers(subject, subject.side, trial.markers)};
  const kin::Side other = subject.side == kin::Side::Right ? kin::Side::Left : kin::Side::Right;
  if (subject.leg(other).present) feet.push_back(foot_markers(subject, other, trial.markers));
  std::map<std::string, std::string> overrides;
  for (const kin::PlateAssignment& p : subject.force_plates)
    overrides[p.plate] = p.foot ? kin::to_string(*p.foot) : "none";
  const std::vector<kin::Stance> all = kin::assign_feet(trial, feet, overrides);
  const std::string foot = kin::to_string(subject.side);
  double span_start = trial.start_time_s(), span_end = trial.end_time_s();
  if (options.require_plate) {
    out.stances = kin::stances_of_foot(all, foot, trial.source);
    // The analysed span: the trial, less any stretch at its start or end where the foot stands
    // on the ground beside the plates (there its ground reaction is unknown); a contact off the
    // plates between two plate stances is an error.
    const kin::MarkerTrajectories& m = trial.markers;
    const auto passes = [&](double a, double b) {
      try {
        kin::require_plate_under_foot(m, feet.front(), out.stances, trial.vertical_axis, a, b);
        return true;
      } catch (const InputError&) {
        return false;
      }
    };
    double first = out.stances.front().start_s, last = out.stances.front().end_s;
    for (const kin::Stance& s : out.stances) {
      first = std::min(first, s.start_s);
      last = std::max(last, s.end_s);
    }
    int lo = 0, hi = m.frame_count() - 1;  // earliest start frame that passes
    for (int a = 0, b = hi; a < b;) {
      const int mid = (a + b) / 2;
      if (passes(m.time(mid), first))
        b = mid;
      else
        a = mid + 1;
      lo = b;
    }
    for (int a = lo, b = m.frame_count() - 1; a < b;) {  // latest end frame that passes
      const int mid = (a + b + 1) / 2;
      if (passes(last, m.time(mid)))
        a = mid;
      else
        b = mid - 1;
      hi = a;
    }
    span_start = m.time(lo);
    span_end = m.time(hi);
    kin::require_plate_under_foot(m, feet.front(), out.stances, trial.vertical_axis, span_start,
                                  span_end);
    if (lo > 0 || hi < m.frame_count() - 1)
      out.notes.push_back("Analysed span t = " + format_number(span_start) + " to " +
                          format_number(span_end) + " s: outside it the " + foot +
                          " foot stands on the ground with no force plate under it.");
  } else {
    for (const kin::Stance& s : all)
      if (s.foot == foot) out.stances.push_back(s);
  }
  std::sort(out.stances.begin(), out.stances.end(),
            [](const kin::Stance& a, const kin::Stance& b) { return a.start_s < b.start_s; });
  for (const kin::Stance& s : out.stances)
    out.notes.push_back(
        "Stance of the " + foot + " foot on " + s.plate + ": t = " + format_number(s.start_s) +
        " to " + format_number(s.end_s) + " s" +
        (s.overridden ? " (set in the subject file)"
                      : " (found from the foot markers, mean distance " +
                            digits(s.mean_distance_m * 1000.0, 3) + " mm from the COP)") +
        ".");

  // 4. Ground reaction per frame.
  const std::vector<kin::GroundReactionSeries> at_frames = kin::ground_reactions_at_frames(trial);
  const int n = trial.markers.frame_count();
  const double h = 1.0 / trial.markers.rate_hz;
  std::vector<kin::RigidTransform> femur(n), tibia(n);
  std::vector<bool> valid(n);
  for (int f = 0; f < n; ++f) {
    const kin::FrameKinematics& k = kinematics.frames[static_cast<std::size_t>(f)];
    valid[f] = k.valid;
    femur[f] = k.femur;
    tibia[f] = k.tibia;
  }
  int skipped = 0;
  for (int f = 0; f < n; ++f) {
    MocapFrame m;
    const double time = trial.markers.time(f);
    if (time < span_start || time > span_end) continue;
    if (!differentiate_pose(femur, valid, f, h, m.femur) ||
        !differentiate_pose(tibia, valid, f, h, m.tibia)) {
      ++skipped;
      continue;
    }
    const kin::FrameKinematics& k = kinematics.frames[static_cast<std::size_t>(f)];
    m.frame = f;
    m.time_s = trial.markers.time(f);
    m.foot = k.foot;
    m.pelvis = k.pelvis;
    m.ankle_centre = k.ankle_centre;
    m.knee = k.knee;
    m.hip = k.hip;
    Vector3d moment_lab = Vector3d::Zero();  // about the lab origin
    double largest = 0.0;
    for (const kin::Stance& s : out.stances) {
      if (m.time_s < s.start_s || m.time_s > s.end_s) continue;
      const kin::GroundReactionSeries& g = at_frames[static_cast<std::size_t>(s.series)];
      if (!g.loaded[static_cast<std::size_t>(f)]) continue;
      const Vector3d& force = g.force_N[static_cast<std::size_t>(f)];
      const Vector3d& cop = g.cop_m[static_cast<std::size_t>(f)];
      // Reported COP: the plate carrying the larger vertical load (exact for one plate).
      const double vertical = force[out.vertical_axis];
      if (!m.loaded || vertical > largest) {
        largest = vertical;
        m.cop_m = cop;
      }
      m.loaded = true;
      m.ground_force_N += force;
      moment_lab += cop.cross(force) + g.free_moment_Nm[static_cast<std::size_t>(f)];
    }
    if (m.loaded) m.ground_moment_Nm = moment_lab - m.ankle_centre.cross(m.ground_force_N);
    out.frames.push_back(m);
  }
  if (out.frames.empty())
    throw InputError(location(trial.source) +
                     "no marker frame has all four segment poses with two valid frames on each "
                     "side (needed for the derivatives)");
  out.notes.push_back(
      "Ground reaction: force plates resampled at the marker frames, summed over the plates "
      "under the " +
      foot +
      " foot, carried through a massless foot to the ankle centre (force "
      "F, moment (COP - ankle) x F + free moment); zero in swing.");
  out.notes.push_back("Derivatives: five-point central differences (4th order) of the poses at " +
                      format_number(trial.markers.rate_hz) +
                      " Hz; rotations through the body-frame rotation vector. Analysed " +
                      std::to_string(out.frames.size()) + " of " + std::to_string(n) + " frames (" +
                      std::to_string(skipped) + " without a full five-frame stencil of poses).");
  return out;
}

}  // namespace jointload::lowerlimb
