#pragma once
// Rollback what-if study (Outten 2005 2.2.2 / 3.3, Table 3.1, Figs 2.14 and 3.14-3.16): how the
// maximum axial tibiofemoral force and the maximum quadriceps force of one subject change when its
// femorotibial contact translates more anteriorly or rolls back further, and (a second what-if
// axis the thesis's model allowed but did not report) when the femur sits further posteriorly on
// the tibia.
//
// Contact edit, exactly as the thesis describes (for its sample TKA subject the images are at
// 0, 30, 60, 90 and 100 deg; in general the LAST TWO increments of the registration table are
// edited: rows first = 0, anchor = n-3, mid = n-2, last = n-1):
//   a(r) = (contact_medial_ap_mm + contact_lateral_ap_mm) / 2, the model's one contact (2.1.3),
//   "overall translation" = a(last) - a(first) (mm, + anterior; -1.85 mm for the sample subject).
//   - last-row position for an overall translation T:   a'(last) = a(first) + T;
//   - mid-row position at the original's proportional distance between anchor and last:
//       p = (a(mid) - a(anchor)) / (a(last) - a(anchor)),  a'(mid) = a(anchor) + p (a'(last) -
//       a(anchor)); when the original a(last) = a(anchor) (p undefined) the flexion proportion
//       (flex(mid) - flex(anchor)) / (flex(last) - flex(anchor)) is used instead;
//   - medial and lateral contacts of each edited row move by the same amount a'(r) - a(r), so the
//     mean moves as required and the medial-lateral difference (femoral rotation) is kept;
//   - every other row and every other channel is unchanged.
// Refit: every case, the in vivo one included, goes through the same fit, so differences come
// from the edit alone: every channel with the default fit options (as `jointload inverse`), except
// the two contact channels, fitted with the fixed degree min(n - 2, 10) (the highest that keeps a
// residual degree of freedom; 3 for five images). Reason: the default CHEPLS rule accepts a
// straight line through the sample TKA's edited five points, which would also move the
// full-extension contact by up to 1.4 mm and so change the translation being studied. The fitted
// curves still need not pass exactly through the edited points: the study reports the fitted
// overall translation beside the nominal one.
//
// Femur shift: femur_pos AP of every row moved by s mm POSTERIORLY in the model frame (image
// component femur_pos_x_mm += m1 s with the mirror of lowerlimb/conventions.hpp), contact pattern
// unchanged: the femur s mm further back on the tibia throughout the bend.
//
// Metrics: maxima over the whole run of tf_axial_bw ("tibiofemoral contact load", Table 3.1),
// quadriceps_bw and hip_resultant_bw; % change = 100 (max - max_in_vivo) / max_in_vivo.
// What a femur shift can change in this model: the knee unknowns (TF force and torques, F_PL and
// so F_Q) come from the tibia's equations, where the femur enters only through the ligament
// forces; a femur shift therefore moves the knee loads only while ligaments are taut, and the hip
// loads through the femur's moment arms and accelerations.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "kinematics_input/registration_table.hpp"
#include "kinematics_input/subject.hpp"
#include "lowerlimb/conventions.hpp"
#include "plot/figures.hpp"
#include "studies/cohort_study.hpp"

namespace jointload::studies {

// Degree of the contact channels' refit for a table of `images` rows (0: too few for a fit).
int contact_fit_degree(std::size_t images);

// (medial + lateral) / 2 of a row, mm.
double average_contact_ap_mm(const kin::RegistrationTable& table, std::size_t row);
// a(last) - a(first), mm.
double overall_contact_translation_mm(const kin::RegistrationTable& table);

struct ContactEdit {
  kin::RegistrationTable table;  // edited copy
  double original_translation_mm = 0.0;
  double proportion = 0.0;  // p above (or the flexion proportion when p was undefined)
  bool flexion_proportion_used = false;
};

// Throws InputError when the table has fewer than 3 rows or T is not finite.
ContactEdit edit_contact_translation(const kin::RegistrationTable& table,
                                     double overall_translation_mm);

// Femur `shift_mm` further posterior (model frame) on the tibia at every row.
kin::RegistrationTable shift_femur_posterior(const kin::RegistrationTable& table, double shift_mm,
                                             const lowerlimb::Mirror& mirror);

struct RollbackOptions {
  std::vector<double> translations_mm = {6, 4, 2, 0, -4, -6};
  std::vector<double> femur_shifts_mm = {-4, -2, 2, 4};  // + posterior; empty: none
  unsigned threads = 0;
  int frames = 101;
  std::ostream* progress = nullptr;
  std::string parameters_override;  // as lowerlimb::load_subject
};

enum class WhatIf { InVivo, ContactTranslation, FemurShift };

struct RollbackCase {
  WhatIf kind = WhatIf::InVivo;
  double value_mm = 0.0;  // overall translation (in vivo: the original's), or the femur shift
  double fitted_translation_mm = 0.0;  // fitted mean contact at last minus first image flexion
  MetricPeak tf_axial, quadriceps;     // maxima (BW) with their flexion
  MetricPeak hip_resultant;            // maximum (BW): what a femur shift moves most
  double tf_axial_change_pct = 0.0, quadriceps_change_pct = 0.0;  // vs in vivo
  double hip_resultant_change_pct = 0.0;
  std::vector<double> image_flexion_deg, image_contact_ap_mm;  // edited table's mean contact
  std::vector<double> flexion_deg, t, contact_ap_mm, tf_axial_bw, quadriceps_bw;  // per frame
  std::vector<std::string> warnings;
};

struct RollbackResult {
  kin::Subject subject;
  std::vector<std::string> input_files;
  std::vector<RollbackCase> cases;  // in vivo first, then the translations, then the femur shifts
  double seconds = 0.0;
  unsigned threads = 1;

  const RollbackCase& in_vivo() const { return cases.front(); }
};

// Throws InputError when the subject has no registration table (a `fitted:` subject cannot be
// edited this way) or a value is not finite.
RollbackResult run_rollback_study(const std::string& subject_yaml, const RollbackOptions& options);

struct RollbackOutputOptions {
  bool plots = true;
  plot::FigureOptions figure;
  bool thesis_reference = false;  // the bundled sample TKA subject: Table 3.1 beside ours
};

// rollback.csv (Table 3.1 equivalent, rows by decreasing translation, the in vivo row flagged),
// femur_shift.csv (when shifts were run), figures fig2_14_contact_patterns, fig3_14_in_vivo_loads,
// fig3_15_max_tf_vs_translation, fig3_16_max_quadriceps_vs_translation, rollback_load_curves,
// femur_shift_max_loads, and report.md, into `folder` (staged and put in place whole,
// common/output_folder.hpp; an input inside the folder is refused).
void write_rollback_outputs(const RollbackResult& result, const std::filesystem::path& folder,
                            const RollbackOutputOptions& options);

// Outten 2005 Table 3.1 (translation mm, TF BW, TF %, quadriceps BW, quadriceps %), in vivo
// included (-1.86 mm).
struct ThesisRollbackRow {
  double translation_mm, tf_bw, tf_pct, quadriceps_bw, quadriceps_pct;
};
// Read from data/references/outten2005.yaml (rollback.table_3_1).
std::vector<ThesisRollbackRow> outten2005_table_3_1();

}  // namespace jointload::studies
