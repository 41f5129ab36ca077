// The inverse model on the bundled sample subject through the installed public API: prints where
// the data was found and the peaks of the axial tibiofemoral and quadriceps forces (in body
// weights), as `jointload inverse` writes them into summary.yaml. Exit 1 on a non-finite peak.
#include <cmath>
#include <exception>
#include <iostream>
#include <jointload/jointload.hpp>

int main() {
  try {
    namespace ll = jointload::lowerlimb;
    const ll::LoadedSubject loaded = ll::load_subject(ll::default_subject_path());
    const ll::InverseRun run = ll::run_inverse(loaded.subject, loaded.kinematics, {});
    const jointload::NumericTable loads = run.result.table();
    std::cout << "data: " << jointload::data_dir().string() << '\n'
              << "subject: " << run.subject_name << '\n'
              << "frames: " << loads.rows.size() << '\n';
    bool finite = true;
    for (const char* column : {"tf_axial_bw", "quadriceps_bw"}) {
      const double peak = jointload::column_extremes(loads, column).peak();
      std::cout << column << " peak: " << jointload::format_number(peak) << '\n';
      finite = finite && std::isfinite(peak);
    }
    return finite ? 0 : 1;
  } catch (const std::exception& error) {
    std::cerr << "consumer: " << error.what() << '\n';
    return 1;
  }
}
