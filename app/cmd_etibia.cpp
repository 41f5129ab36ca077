// `jointload etibia`: the Grand Challenge eTibia load-cell CSV -> the measured-force CSV that
// `jointload mocap --measured` reads (kinematics_input/etibia.hpp has the coefficients).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "kinematics_input/etibia.hpp"

namespace jointload::app {
namespace {

struct EtibiaArguments {
  std::string input;
  std::string output;
};

void run_etibia(const EtibiaArguments& a) {
  refuse_output_over_input(a.output, a.input);
  const kin::MeasuredKneeForce force = kin::read_etibia_forces(a.input);
  const std::string parent = std::filesystem::path(a.output).parent_path().string();
  if (!parent.empty()) ensure_directory(parent);
  write_csv(a.output, kin::measured_force_table(force));  // written whole or not at all
  std::cout << "Wrote " << a.output << " (" << force.time_s.size() << " rows, "
            << force.time_s.front() << "-" << force.time_s.back() << " s)\n";
}

void setup(CLI::App& command) {
  auto args = std::make_shared<EtibiaArguments>();
  command
      .add_option("forces", args->input,
                  "eTibia load cells, the Grand Challenge *_knee_forces.csv: Time(sec), PM, AM, "
                  "AL, PL in lbf (CR, LF or CR LF line ends)")
      ->required();
  command
      .add_option("-o,--output", args->output,
                  "measured-force CSV to write: time_s, total_N, medial_N, lateral_N (total = "
                  "4.4482216 x (PM+AM+AL+PL); medial = 4.4482216 x (0.9871 AM + 0.9683 PM + "
                  "0.0387 AL + 0.0211 PL); lateral = total - medial)")
      ->required();
  command.callback([args] { run_etibia(*args); });
}

const bool registered = register_command(
    "etibia", "convert Grand Challenge eTibia load cells (lbf) to a measured knee force CSV (N)",
    60, &setup);

}  // namespace
}  // namespace jointload::app
