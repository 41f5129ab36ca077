#pragma once
// The forward knee model's standard figures (Engin & Moeinzadeh 1982, Figs 35-56) and key numbers,
// from its result table alone (common/output.hpp NumericTable), so the forward command writes them
// in two calls. Columns used (SI; see lowerlimb's forward model header for frames and signs):
//   t_s, flexion_deg, xc_m (contact point on the femur, fixed frame x), xpc_m (contact point on the
//   tibia, tibial frame x'), contact_N (normal contact force, bilateral: may dip below 0),
//   lig_MC_N, lig_LC_N, lig_AC_N, lig_PC_N (tension >= 0), energy_internal_J, work_external_J.
// Figures are drawn in mm, N, J, deg and s.
#include <filesystem>
#include <vector>

#include "common/output.hpp"
#include "lowerlimb/forward_run.hpp"
#include "plot/figures.hpp"
#include "report/report.hpp"

namespace jointload::report {

// Writes into `folder`: forward_ligament_forces, forward_contact_force (each versus time and versus
// flexion, two panels), forward_contact_points (versus flexion), forward_energy (versus time).
// Throws std::invalid_argument naming a missing column or an empty table.
std::vector<plot::WrittenFigure> write_forward_figures(const NumericTable& results,
                                                       const std::filesystem::path& folder,
                                                       const plot::FigureOptions& options = {});

// Writes into `folder` the sweep's figure forward_sweep_turning_times: the turning time (the
// maximum extension the report's Figs 49-52 read off) against the pulse amplitude, one line per
// pulse duration, one panel per pulse shape; pulses that stopped otherwise (NaN) leave gaps.
plot::WrittenFigure write_sweep_figure(const lowerlimb::ForwardSweep& sweep,
                                       const std::filesystem::path& folder,
                                       const plot::FigureOptions& options = {});

// Peak ligament forces, minimum and peak contact force, flexion range, largest |internal -
// external| energy difference, with the report's qualitative results as references.
void add_forward_key_numbers(RunReport& report, const NumericTable& results);

}  // namespace jointload::report
