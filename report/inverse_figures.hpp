#pragma once
// The inverse run's standard figures (Outten 2005 Figs 3.4-3.12, 4.1-4.2) and key numbers, from its
// loads table alone (lowerlimb/inverse_run.hpp columns).
//
// Figure files (stem.png, stem.svg, stem.csv; each figure: left panel versus flexion, right panel
// versus time), signs as lowerlimb/conventions.hpp section 4 and the thesis's captions:
//   fig3_4_tf_forces        F_TF-1 (+ posterior on the femur), F_TF-2 (axial, + compression),
//                           F_TF-3 (+ medial on the femur)                        (BW)
//   tf_compartments         medial and lateral compartment forces and the axial total (BW), when
//                           the table has them (lowerlimb/compartment_split.hpp)
//   fig3_5_knee_torques     T_TF-1 (+ valgus-inducing), T_TF-2 (+ internal tibial rotation) (BW m)
//   fig3_6_patellar_forces  F_Q, F_PL, F_PFn, F_PFml (+ medial on the femur)      (BW)
//   fig3_7_hip_forces       F_H-1 (+ posterior), F_H-2 (+ downward), F_H-3 (+ medial), on the femur
//   fig3_8_hip_torques      T_H-1 (+ abducting), T_H-2 (+ internal), T_H-3 (+ extending)  (BW m)
//   fig3_9_cruciate_strains, fig3_10_cruciate_forces (N)      only bundles the subject has
//   fig3_11_collateral_strains, fig3_12_collateral_forces (N)
//   fig4_extensor_ratios    F_PL/F_Q and F_PFn/F_Q versus flexion (Gill & O'Connor 1996)
#include <filesystem>
#include <string>
#include <vector>

#include "common/output.hpp"
#include "plot/figures.hpp"
#include "report/report.hpp"

namespace jointload::report {

// The figure set above from an inverse loads table (lowerlimb/inverse_run.hpp columns). Figures
// whose columns are all absent (no cruciates) are left out. Throws std::invalid_argument when
// t, flexion_deg or a core load column is missing.
std::vector<plot::WrittenFigure> write_inverse_figures(const NumericTableView& loads,
                                                       const std::filesystem::path& folder,
                                                       const plot::FigureOptions& options = {});

// Peaks and sign changes the thesis reports for its sample subject (3.1), added to `report`.
// With `thesis_reference` each number carries Outten's value as its reference.
void add_inverse_key_numbers(RunReport& report, const NumericTableView& loads,
                             bool thesis_reference);

// Flexion (deg) at the first sign change of `column` (linear interpolation between frames);
// NaN when the column never changes sign (zeros do not count as a change).
double first_sign_change_flexion(const NumericTableView& loads, const std::string& column);
}  // namespace jointload::report
