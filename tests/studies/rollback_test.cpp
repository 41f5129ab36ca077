// studies/rollback_study.hpp: the thesis's contact edit (100 deg position from the overall
// translation, 90 deg position at the original's proportional distance from 60 deg, the same shift
// for medial and lateral), the femur shift's mirror sign, and the study on the bundled sample TKA
// subject against the direction of every change in Outten 2005 Table 3.1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"
#include "kinematics_input/registration_table.hpp"
#include "studies/rollback_study.hpp"
#include "tests/image_checks.hpp"

namespace jointload::studies {
namespace {

using kin::Channel;

kin::RegistrationTable sample_tka_table() {
  return kin::read_registration((data_dir() / "subjects" / "sample_tka_registration.csv").string());
}

// A 7-image table with random (seeded) contacts and other channels.
kin::RegistrationTable random_table(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  kin::RegistrationTable t;
  t.source = "random";
  for (int r = 0; r < 7; ++r) {
    t.flexion_deg.push_back(15.0 * r);
    t.line_numbers.push_back(r + 2);
    for (auto& column : t.channel) column.push_back(u(rng));
  }
  return t;
}

double medial(const kin::RegistrationTable& t, std::size_t r) {
  return t.values(Channel::ContactMedialAp)[r];
}
double lateral(const kin::RegistrationTable& t, std::size_t r) {
  return t.values(Channel::ContactLateralAp)[r];
}

void expect_thesis_rules(const kin::RegistrationTable& original, double translation) {
  const ContactEdit edit = edit_contact_translation(original, translation);
  const kin::RegistrationTable& e = edit.table;
  const std::size_t n = original.frames(), anchor = n - 3, mid = n - 2, last = n - 1;
  // 100 deg rule: the overall translation is the requested one.
  EXPECT_NEAR(overall_contact_translation_mm(e), translation, 1e-12);
  EXPECT_NEAR(edit.original_translation_mm, overall_contact_translation_mm(original), 1e-12);
  // 90 deg rule: the same proportional distance between the 60 and 100 deg positions.
  const double p_original =
      (average_contact_ap_mm(original, mid) - average_contact_ap_mm(original, anchor)) /
      (average_contact_ap_mm(original, last) - average_contact_ap_mm(original, anchor));
  const double p_edited = (average_contact_ap_mm(e, mid) - average_contact_ap_mm(e, anchor)) /
                          (average_contact_ap_mm(e, last) - average_contact_ap_mm(e, anchor));
  EXPECT_NEAR(p_edited, p_original, 1e-9) << translation;
  EXPECT_NEAR(edit.proportion, p_original, 1e-12);
  EXPECT_FALSE(edit.flexion_proportion_used);
  // Medial and lateral moved together: the medial-lateral difference of every row is kept.
  for (std::size_t r = 0; r < n; ++r)
    EXPECT_NEAR(medial(e, r) - lateral(e, r), medial(original, r) - lateral(original, r), 1e-12);
  // Rows before the last two increments and every other channel are untouched.
  for (std::size_t r = 0; r <= anchor; ++r) {
    EXPECT_EQ(medial(e, r), medial(original, r));
    EXPECT_EQ(lateral(e, r), lateral(original, r));
  }
  for (const Channel c : kin::kAllChannels) {
    if (c == Channel::ContactMedialAp || c == Channel::ContactLateralAp) continue;
    EXPECT_EQ(e.values(c), original.values(c)) << kin::column_name(c);
  }
  EXPECT_EQ(e.flexion_deg, original.flexion_deg);
}

TEST(RollbackEdit, SampleTkaMeetsThe100And90DegreeRules) {
  const kin::RegistrationTable original = sample_tka_table();
  ASSERT_EQ(original.frames(), 5u);
  EXPECT_EQ(original.flexion_deg[2], 60.0);  // anchor, mid, last = 60, 90, 100 deg
  EXPECT_EQ(original.flexion_deg[3], 90.0);
  EXPECT_EQ(original.flexion_deg[4], 100.0);
  // The subject's in vivo mean contact translation (thesis: -1.86 mm, the reconstruction -1.85).
  EXPECT_NEAR(overall_contact_translation_mm(original), -1.86, 0.02);
  for (const double t : {6.0, 4.0, 2.0, 0.0, -4.0, -6.0}) expect_thesis_rules(original, t);
}

TEST(RollbackEdit, RandomTablesMeetTheRules) {
  for (unsigned seed = 1; seed <= 5; ++seed)
    for (const double t : {7.5, -3.25, 0.0}) expect_thesis_rules(random_table(seed), t);
}

TEST(RollbackEdit, InVivoTranslationReproducesTheOriginal) {
  const kin::RegistrationTable original = sample_tka_table();
  const ContactEdit edit =
      edit_contact_translation(original, overall_contact_translation_mm(original));
  for (std::size_t r = 0; r < original.frames(); ++r) {
    EXPECT_NEAR(medial(edit.table, r), medial(original, r), 1e-12);
    EXPECT_NEAR(lateral(edit.table, r), lateral(original, r), 1e-12);
  }
}

TEST(RollbackEdit, FlexionProportionWhenTheOriginalProportionIsUndefined) {
  kin::RegistrationTable t = random_table(9);
  // Make the last image's mean contact equal the anchor's.
  auto& m = t.channel[kin::index(Channel::ContactMedialAp)];
  auto& l = t.channel[kin::index(Channel::ContactLateralAp)];
  m[6] = m[4];
  l[6] = l[4];
  const ContactEdit edit = edit_contact_translation(t, 3.0);
  EXPECT_TRUE(edit.flexion_proportion_used);
  EXPECT_NEAR(edit.proportion, (75.0 - 60.0) / (90.0 - 60.0), 1e-12);
  EXPECT_NEAR(overall_contact_translation_mm(edit.table), 3.0, 1e-12);
}

TEST(RollbackEdit, TooFewImagesAndNonFiniteTranslationAreInputErrors) {
  kin::RegistrationTable t = random_table(3);
  EXPECT_THROW(edit_contact_translation(t, NAN), InputError);
  t.flexion_deg.resize(2);
  for (auto& c : t.channel) c.resize(2);
  try {
    edit_contact_translation(t, 1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 images"), std::string::npos) << e.what();
  }
}

TEST(RollbackEdit, ContactRefitDegree) {
  EXPECT_EQ(contact_fit_degree(5), 3);
  EXPECT_EQ(contact_fit_degree(3), 1);
  EXPECT_EQ(contact_fit_degree(2), 0);
  EXPECT_EQ(contact_fit_degree(40), 10);
}

TEST(FemurShift, PosteriorInTheModelFrameForEverySideAndFacing) {
  const kin::RegistrationTable original = random_table(4);
  for (const kin::Side side : {kin::Side::Left, kin::Side::Right})
    for (const kin::Facing facing : {kin::Facing::Left, kin::Facing::Right}) {
      const lowerlimb::Mirror mirror = lowerlimb::mirror_for(side, facing);
      const kin::RegistrationTable shifted = shift_femur_posterior(original, 2.5, mirror);
      for (std::size_t r = 0; r < original.frames(); ++r) {
        const double image_delta =
            shifted.values(Channel::FemurPosX)[r] - original.values(Channel::FemurPosX)[r];
        // Canonical component = m1 x image component; + canonical x = posterior.
        EXPECT_NEAR(mirror.component_sign(0) * image_delta, 2.5, 1e-12);
        EXPECT_EQ(shifted.values(Channel::FemurPosY)[r], original.values(Channel::FemurPosY)[r]);
        EXPECT_EQ(shifted.values(Channel::ContactMedialAp)[r],
                  original.values(Channel::ContactMedialAp)[r]);
      }
    }
  // Facing right flips the image AP axis.
  const kin::RegistrationTable right = shift_femur_posterior(
      original, 1.0, lowerlimb::mirror_for(kin::Side::Left, kin::Facing::Right));
  EXPECT_NEAR(right.values(Channel::FemurPosX)[0] - original.values(Channel::FemurPosX)[0], -1.0,
              1e-12);
}

class RollbackStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    RollbackOptions options;  // the thesis's translations
    options.femur_shifts_mm = {-3, 3};
    options.threads = 2;
    result_ = new RollbackResult(
        run_rollback_study((data_dir() / "subjects" / "sample_tka.yaml").string(), options));
  }
  static void TearDownTestSuite() {
    delete result_;
    result_ = nullptr;
  }
  static RollbackResult* result_;
};
RollbackResult* RollbackStudy::result_ = nullptr;

TEST_F(RollbackStudy, CasesInOrderWithTheInVivoReferenceFirst) {
  const RollbackResult& r = *result_;
  ASSERT_EQ(r.cases.size(), 1u + 6u + 2u);
  EXPECT_EQ(r.cases[0].kind, WhatIf::InVivo);
  EXPECT_NEAR(r.in_vivo().value_mm, -1.85, 1e-9);
  EXPECT_EQ(r.in_vivo().tf_axial_change_pct, 0.0);
  EXPECT_EQ(r.in_vivo().quadriceps_change_pct, 0.0);
  EXPECT_EQ(r.cases[1].kind, WhatIf::ContactTranslation);
  EXPECT_EQ(r.cases[1].value_mm, 6.0);
  EXPECT_EQ(r.cases[7].kind, WhatIf::FemurShift);
  EXPECT_GT(r.in_vivo().tf_axial.value, 0.0);
  EXPECT_GT(r.in_vivo().quadriceps.value, 0.0);
}

TEST_F(RollbackStudy, LoadsRiseWithAnteriorTranslationAndFallWithRollback) {
  const RollbackResult& r = *result_;
  // Contact cases sorted by translation, the in vivo one among them (-1.85 mm).
  std::vector<const RollbackCase*> sorted;
  for (const RollbackCase& c : r.cases)
    if (c.kind != WhatIf::FemurShift) sorted.push_back(&c);
  std::sort(sorted.begin(), sorted.end(),
            [](const RollbackCase* a, const RollbackCase* b) { return a->value_mm < b->value_mm; });
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    EXPECT_GT(sorted[i]->tf_axial.value, sorted[i - 1]->tf_axial.value)
        << sorted[i]->value_mm << " vs " << sorted[i - 1]->value_mm;
    EXPECT_GT(sorted[i]->quadriceps.value, sorted[i - 1]->quadriceps.value)
        << sorted[i]->value_mm << " vs " << sorted[i - 1]->value_mm;
    // The refitted curves keep the order of the nominal translations.
    EXPECT_GT(sorted[i]->fitted_translation_mm, sorted[i - 1]->fitted_translation_mm);
  }
}

TEST_F(RollbackStudy, PercentChangesHaveTheSignsOfTable3_1) {
  // Held for the loop: a pointer into the returned temporary would dangle (ASan found it).
  const std::vector<ThesisRollbackRow> table = outten2005_table_3_1();
  for (const RollbackCase& c : result_->cases) {
    if (c.kind != WhatIf::ContactTranslation) continue;
    const ThesisRollbackRow* row = nullptr;
    for (const ThesisRollbackRow& t : table)
      if (t.translation_mm == c.value_mm) row = &t;
    ASSERT_NE(row, nullptr) << c.value_mm;
    EXPECT_EQ(std::signbit(c.tf_axial_change_pct), std::signbit(row->tf_pct)) << c.value_mm;
    EXPECT_EQ(std::signbit(c.quadriceps_change_pct), std::signbit(row->quadriceps_pct))
        << c.value_mm;
    EXPECT_NE(c.tf_axial_change_pct, 0.0);
    // Consistency of the % with the maxima.
    EXPECT_NEAR(c.tf_axial_change_pct,
                100.0 * (c.tf_axial.value / result_->in_vivo().tf_axial.value - 1.0), 1e-9);
  }
}

TEST_F(RollbackStudy, EditedImagesAndFemurShiftCasesAreRecorded) {
  for (const RollbackCase& c : result_->cases) {
    ASSERT_EQ(c.image_contact_ap_mm.size(), 5u);
    if (c.kind == WhatIf::ContactTranslation) {
      EXPECT_NEAR(c.image_contact_ap_mm.back() - c.image_contact_ap_mm.front(), c.value_mm, 1e-12);
    }
    if (c.kind == WhatIf::FemurShift) {
      const RollbackCase& in_vivo = result_->in_vivo();
      // Contact pattern unchanged. The knee unknowns come from the tibia's equations, where the
      // femur enters only through ligament forces, and this subject's ligaments carry load only
      // at full extension (where their reference lengths are taken): the knee loads stay, the
      // hip reaction moves with the femur.
      EXPECT_EQ(c.image_contact_ap_mm, in_vivo.image_contact_ap_mm);
      EXPECT_NEAR(c.tf_axial.value, in_vivo.tf_axial.value, 1e-9 * in_vivo.tf_axial.value);
      EXPECT_NEAR(c.quadriceps.value, in_vivo.quadriceps.value, 1e-9 * in_vivo.quadriceps.value);
      EXPECT_GT(std::abs(c.hip_resultant.value - in_vivo.hip_resultant.value),
                1e-9 * in_vivo.hip_resultant.value);
    }
    EXPECT_EQ(c.tf_axial_bw.size(), 101u);
  }
}

// Issue 16's rollback figures, as written: Fig 3.15's title ran off both edges of the page, and the
// femur-shift figure zoomed the unchanged knee loads (1e-9 of their value) to fill the panel.
TEST_F(RollbackStudy, FiguresKeepTheTitleOnThePageAndANullResultFlat) {
  const std::filesystem::path folder = testing::fresh_folder("rollback_figures");
  RollbackOutputOptions options;
  options.figure.formats = {plot::ImageFormat::png, plot::ImageFormat::svg};
  write_rollback_outputs(*result_, folder / "out", options);
  const testing::GreyImage title =
      testing::read_grey_png(folder / "out" / "fig3_15_max_tf_vs_translation.png");
  ASSERT_GT(title.width, 0u);
  const testing::InkBox top = testing::ink_box(title, 0, title.height / 6);
  ASSERT_TRUE(top.any);
  EXPECT_GE(top.x0, title.width / 100);
  EXPECT_LE(top.x1, title.width - 1 - title.width / 100);

  // The TF panel (leftmost third of the page): its y tick labels (right-aligned) span at least a
  // fifth of the maximum load, and the flat line sits inside them.
  const auto texts = testing::svg_texts(folder / "out" / "femur_shift_max_loads.svg");
  double page_width = 0.0;
  for (const auto& t : texts) page_width = std::max(page_width, t.x);
  std::vector<double> ticks;
  for (const auto& t : texts) {
    double value = 0.0;
    if (t.x < page_width / 3.0 && t.anchor == "end" && parse_double(t.text, value))
      ticks.push_back(value);
  }
  ASSERT_GE(ticks.size(), 2u);
  const auto [lo, hi] = std::minmax_element(ticks.begin(), ticks.end());
  const double tf = result_->in_vivo().tf_axial.value;
  EXPECT_GE(*hi - *lo, 0.2 * tf) << *lo << " .. " << *hi;
  EXPECT_LT(*lo, tf);
  EXPECT_GT(*hi, tf);
}

TEST(RollbackStudyInput, NonFiniteValuesAreRejected) {
  RollbackOptions options;
  options.translations_mm = {1.0, INFINITY};
  EXPECT_THROW(run_rollback_study((data_dir() / "subjects" / "sample_tka.yaml").string(), options),
               InputError);
}

}  // namespace
}  // namespace jointload::studies
