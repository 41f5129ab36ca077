// `jointload trial`: what a motion-capture trial holds, as YAML on stdout (markers with their
// gaps, rates, frames, force plates with type, corners and loaded intervals, time span), to help
// write a subject file. Reads through kinematics_input/trial_file.hpp; nothing is filtered.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.hpp"
#include "common/error.hpp"
#include "kinematics_input/c3d_file.hpp"
#include "kinematics_input/force_plate.hpp"
#include "kinematics_input/gap_fill.hpp"
#include "kinematics_input/trial_file.hpp"

namespace jointload::app {
namespace {

struct TrialArguments {
  std::string trial;
  std::string grf;
  double threshold_N = 20.0;
};

void vector3(YAML::Emitter& out, const Eigen::Vector3d& v) {
  out << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

void stances(YAML::Emitter& out, const kin::GroundReactionSeries& s, int vertical) {
  out << YAML::Key << "loaded_intervals" << YAML::Value << YAML::BeginSeq;
  for (const kin::Stance& st : kin::find_stances(s)) {
    double peak = 0.0;
    for (int k = st.first_sample; k <= st.last_sample; ++k)
      peak = std::max(peak, s.force_N[k][vertical]);
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "start_s" << YAML::Value << st.start_s
        << YAML::Key << "end_s" << YAML::Value << st.end_s << YAML::Key << "peak_vertical_N"
        << YAML::Value << peak << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void run_trial(const TrialArguments& a) {
  if (!(a.threshold_N >= 0.0) || !std::isfinite(a.threshold_N))
    throw InputError(location("", 0, "--threshold") + "must be a force >= 0 N");
  std::string format = "trc";
  kin::MotionCaptureTrial t;
  if (a.grf.empty() && a.trial.size() > 4 &&
      (a.trial.substr(a.trial.size() - 4) == ".c3d" ||
       a.trial.substr(a.trial.size() - 4) == ".C3D")) {
    const kin::C3dContents c = kin::read_c3d_file(a.trial);
    t = c.trial;
    format = std::string("C3D (") + kin::processor_name(c.format.processor) + ", " +
             (c.format.float_data ? "float" : "integer") + " data, POINT:UNITS " +
             c.format.point_units + ")";
  } else {
    t = kin::read_trial(a.trial, a.grf);
  }
  const kin::MarkerTrajectories& m = t.markers;
  YAML::Emitter out;
  out.SetDoublePrecision(7);
  out << YAML::BeginMap;
  out << YAML::Key << "trial" << YAML::Value << a.trial;
  if (!a.grf.empty()) out << YAML::Key << "grf" << YAML::Value << a.grf;
  out << YAML::Key << "format" << YAML::Value << format;
  out << YAML::Key << "vertical_axis" << YAML::Value << std::string(1, "xyz"[t.vertical_axis]);
  out << YAML::Key << "time" << YAML::Value << YAML::BeginMap << YAML::Key << "start_s"
      << YAML::Value << t.start_time_s() << YAML::Key << "end_s" << YAML::Value << t.end_time_s()
      << YAML::Key << "duration_s" << YAML::Value << t.end_time_s() - t.start_time_s()
      << YAML::EndMap;
  out << YAML::Key << "markers" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rate_hz" << YAML::Value << m.rate_hz;
  out << YAML::Key << "frames" << YAML::Value << m.frame_count();
  out << YAML::Key << "first_frame" << YAML::Value << m.first_frame;
  out << YAML::Key << "count" << YAML::Value << m.names.size();
  out << YAML::Key << "list" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < m.names.size(); ++i) {
    const std::vector<kin::MarkerGap> gaps = kin::find_gaps(m, static_cast<int>(i));
    int missing = 0, longest = 0;
    for (const kin::MarkerGap& g : gaps) {
      missing += g.last - g.first + 1;
      longest = std::max(longest, g.last - g.first + 1);
    }
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.names[i]
        << YAML::Key << "gaps" << YAML::Value << gaps.size() << YAML::Key << "missing_frames"
        << YAML::Value << missing << YAML::Key << "longest_gap_frames" << YAML::Value << longest
        << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  if (!t.analog.names.empty()) {
    out << YAML::Key << "analog" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "rate_hz" << YAML::Value << t.analog.rate_hz;
    out << YAML::Key << "channels" << YAML::Value << YAML::BeginSeq;
    for (std::size_t c = 0; c < t.analog.names.size(); ++c)
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << t.analog.names[c]
          << YAML::Key << "unit" << YAML::Value << t.analog.units[c] << YAML::EndMap;
    out << YAML::EndSeq << YAML::EndMap;
  }
  kin::ContactOptions contact;
  contact.threshold_N = a.threshold_N;
  if (!t.plates.empty()) {
    out << YAML::Key << "force_plates" << YAML::Value << YAML::BeginSeq;
    for (const kin::ForcePlateRecord& p : t.plates) {
      out << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << p.name;
      out << YAML::Key << "type" << YAML::Value << p.type;
      out << YAML::Key << "rate_hz" << YAML::Value << p.rate_hz;
      out << YAML::Key << "samples" << YAML::Value << p.sample_count();
      out << YAML::Key << "file_holds_reaction" << YAML::Value << p.file_holds_reaction;
      out << YAML::Key << "corners_m" << YAML::Value << YAML::BeginSeq;
      for (const Eigen::Vector3d& c : p.corners_m) vector3(out, c);
      out << YAML::EndSeq;
      out << YAML::Key << "surface_centre_m" << YAML::Value;
      vector3(out, p.surface_centre_m());
      out << YAML::Key << "origin_m" << YAML::Value;
      vector3(out, p.origin_m);
      stances(out, kin::ground_reaction(p, t.vertical_axis, contact), t.vertical_axis);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!t.ground_reactions.empty()) {
    out << YAML::Key << "ground_reactions" << YAML::Value << YAML::BeginSeq;
    for (kin::GroundReactionSeries s : t.ground_reactions) {
      kin::apply_contact_threshold(s, t.vertical_axis, contact);
      out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name << YAML::Key
          << "rate_hz" << YAML::Value << s.rate_hz << YAML::Key << "samples" << YAML::Value
          << s.sample_count();
      stances(out, s, t.vertical_axis);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::Key << "contact_threshold_N" << YAML::Value << a.threshold_N;
  out << YAML::EndMap;
  std::cout << out.c_str() << '\n';
}

void setup(CLI::App& command) {
  auto args = std::make_shared<TrialArguments>();
  command
      .add_option("trial", args->trial,
                  "motion-capture trial: a C3D file (markers, analog, force plates of types 2, 3, "
                  "4), or an OpenSim .trc marker file")
      ->required();
  command.add_option("--grf", args->grf,
                     "OpenSim ground-reaction .mot/.sto (ground_force_v*, ground_force_p*, "
                     "ground_torque_*; prefixes like 1_ or r_) to go with a .trc");
  command.add_option("--threshold", args->threshold_N,
                     "vertical force [N] above which a plate counts as loaded (default 20)");
  command.callback([args] { run_trial(*args); });
}

const bool registered = register_command(
    "trial", "describe a motion-capture trial (C3D, or .trc with --grf) as YAML", 30, &setup);

}  // namespace
}  // namespace jointload::app
