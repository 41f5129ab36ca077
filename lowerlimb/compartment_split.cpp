#include "lowerlimb/compartment_split.hpp"

#include <algorithm>
#include <cmath>

#include "common/output.hpp"

namespace jointload::lowerlimb {

CompartmentLoads split_compartments(double compression, double ap_torque, double lateral_sign,
                                    double medial_ml, double lateral_ml) {
  const double span = lateral_ml - medial_ml;
  const double moment = lateral_sign * ap_torque;
  return {(lateral_ml * compression - moment) / span, (moment - medial_ml * compression) / span};
}

int lift_off_code(const CompartmentLoads& loads) {
  return (loads.medial < 0.0 ? 1 : 0) + (loads.lateral < 0.0 ? 2 : 0);
}

namespace {

// Contacts closer than this (m) have no determinate split.
constexpr double kMinimumSpanM = 1e-4;

class CompartmentSplit : public model::FrameElement {
 public:
  CompartmentSplit(const YamlNode& spec, model::Builder& b) {
    axial_ = b.quantity(spec.child("axial_force"));
    torque_ = b.quantity(spec.child("ap_torque"));
    const YamlNode sign = spec.child("lateral_sign");
    lateral_sign_ = b.number(sign);
    if (lateral_sign_ != 1.0 && lateral_sign_ != -1.0) sign.fail("must be 1 or -1");
    reference_ml_ = b.number(spec.child("reference_ml_m"));
    medial_ml_ = b.number(spec.child("medial_ml_m"));
    lateral_ml_ = b.number(spec.child("lateral_ml_m"));
    if (!(lateral_ml_ - medial_ml_ >= kMinimumSpanM))
      spec.child("lateral_ml_m")
          .fail("must lie at least 0.1 mm lateral of medial_ml_m (" + format_number(medial_ml_) +
                " m)");
    model::QuantityLayout& q = b.model().quantities;
    registration_medial_ = q.find("contact_medial_ml");
    registration_lateral_ = q.find("contact_lateral_ml");
    if ((registration_medial_ < 0) != (registration_lateral_ < 0)) registration_medial_ = -1;
    using model::Dimension;
    medial_ = q.add("tf_medial", Dimension::Force);
    lateral_ = q.add("tf_lateral", Dimension::Force);
    lift_off_ = q.add("tf_lift_off", Dimension::None);
    medial_used_ = q.add("compartment.medial_ml", Dimension::Length);
    lateral_used_ = q.add("compartment.lateral_ml", Dimension::Length);
    source_ = q.add("compartment.ml_from_registration", Dimension::None);
  }

  bool before_solve(const model::Model& /*model*/, model::Data& data, double /*t*/) const override {
    const bool registered = registration_medial_ >= 0;
    const double medial = registered ? data.quantity(registration_medial_) : medial_ml_;
    const double lateral = registered ? data.quantity(registration_lateral_) : lateral_ml_;
    data.quantity(medial_used_) = medial;
    data.quantity(lateral_used_) = lateral;
    data.quantity(source_) = registered ? 1.0 : 0.0;
    if (!(lateral - medial >= kMinimumSpanM)) {
      data.status.model_message = "compartment split: the lateral contact (" +
                                  format_number(lateral * 1e3) +
                                  " mm) is not lateral of the medial one (" +
                                  format_number(medial * 1e3) + " mm), so no split exists";
      return false;
    }
    return true;
  }

  void after_solve(const model::Model& /*model*/, model::Data& data) const override {
    const CompartmentLoads loads = split_compartments(
        -data.quantity(axial_), data.quantity(torque_), lateral_sign_,
        data.quantity(medial_used_) - reference_ml_, data.quantity(lateral_used_) - reference_ml_);
    data.quantity(medial_) = loads.medial;
    data.quantity(lateral_) = loads.lateral;
    data.quantity(lift_off_) = lift_off_code(loads);
  }

 private:
  int axial_ = -1, torque_ = -1;
  double lateral_sign_ = 1.0, reference_ml_ = 0.0, medial_ml_ = 0.0, lateral_ml_ = 0.0;
  int registration_medial_ = -1, registration_lateral_ = -1;
  int medial_ = -1, lateral_ = -1, lift_off_ = -1, medial_used_ = -1, lateral_used_ = -1,
      source_ = -1;
};

}  // namespace

std::vector<std::string> lift_off_warnings(const model::RunResult& result,
                                           const std::string& located_by) {
  std::vector<std::string> warnings;
  if (!result.has_column("tf_lift_off")) return warnings;
  const std::vector<double> code = result.column("tf_lift_off");
  const std::vector<double> where = result.column(located_by);
  const char* names[2] = {"medial", "lateral"};
  for (int side = 0; side < 2; ++side) {
    const int bit = 1 << side;
    std::size_t count = 0;
    double low = 0.0, high = 0.0;
    for (std::size_t f = 0; f < code.size(); ++f) {
      if (!(static_cast<int>(code[f]) & bit)) continue;
      low = count == 0 ? where[f] : std::min(low, where[f]);
      high = count == 0 ? where[f] : std::max(high, where[f]);
      ++count;
    }
    if (count > 0)
      warnings.push_back(
          std::string("compartment lift-off: the ") + names[side] + " contact would pull in " +
          std::to_string(count) + " of " + std::to_string(code.size()) + " frames (" + located_by +
          " " + format_number(low) + " to " + format_number(high) + "; tf_lift_off column)");
  }
  return warnings;
}

void register_compartment_element(model::ElementRegistry& registry) {
  registry.add("compartment_split", [](const YamlNode& spec, model::Builder& b) {
    return std::make_unique<CompartmentSplit>(spec, b);
  });
}

}  // namespace jointload::lowerlimb
