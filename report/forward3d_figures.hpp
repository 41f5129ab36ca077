#pragma once
// Figures and key numbers of Engin's 3-D knee (lowerlimb/forward_knee3d_run.hpp), from its result
// table alone (columns: forward3d_columns). Drawn in mm, deg, N, J and s.
#include <filesystem>
#include <vector>

#include "common/output.hpp"
#include "lowerlimb/forward_knee3d_run.hpp"
#include "plot/figures.hpp"
#include "report/report.hpp"

namespace jointload::report {

// Writes into `folder`: forward3d_motion (translations of the tibial centre of mass and the three
// anatomical angles versus time), forward3d_contact_forces (medial and lateral),
// forward3d_ligament_forces (every bundle), forward3d_energy (kinetic + elastic, work of the pulse,
// their balance). Throws std::invalid_argument naming a missing column or an empty table.
std::vector<plot::WrittenFigure> write_forward3d_figures(const NumericTable& results,
                                                         const std::filesystem::path& folder,
                                                         const plot::FigureOptions& options = {});

// Peak medial and lateral contact forces, peak bundle forces, angle ranges, energy balance.
void add_forward3d_key_numbers(RunReport& report, const lowerlimb::Knee3dRun& run);

}  // namespace jointload::report
