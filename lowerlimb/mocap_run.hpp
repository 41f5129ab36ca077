#pragma once
// The gait-lab knee model (data/models/mocap_knee.yaml) compiled for one prepared trial
// (lowerlimb/mocap_trial.hpp) and solved at every analysed frame, t in trial seconds.
//
// Subject scaling, written into the model's generated parameters (model/compile.hpp): thigh and
// shank masses, mass centres and central inertias from de Leva (1996) Table 4
// (lowerlimb/anthropometry.hpp) for the subject's sex and mass, with the femur and tibia lengths
// between the joint centres the trial gave; landmark positions (tibial tuberosity, quadriceps
// origin, contact point) scaled by bone length; the side; gravity along the lab's vertical axis.
// The foot is massless (its 1.4 % of body mass is left out: the ground reaction goes straight to
// the ankle centre).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lowerlimb/mocap_trial.hpp"
#include "model/model.hpp"
#include "model/run_result.hpp"

namespace jointload::lowerlimb {

struct MocapModelOptions {
  std::string description;        // default: the bundled data/models/mocap_knee.yaml
  std::string parameters;         // user parameter file layered over the description's
  double gravity_m_s2 = 9.80665;  // magnitude, along minus the lab's vertical axis
  std::string flexors;            // "" (the parameters'), morrison, hamstrings, gastrocnemius
  double gastrocnemius_ankle_share = -1.0;  // < 0: the parameters' (0 = off)
};

struct MocapRun {
  std::unique_ptr<model::Model> model;
  model::RunResult result;
  std::vector<double> times;
  std::string generated_parameters;  // YAML text, for the report
  double body_weight_N = 0.0;        // mass x gravity magnitude (9.80665 m/s^2 when g = 0)
};

// The generated parameters (YAML text) for the trial's subject.
std::string mocap_parameters(const MocapTrialData& trial, kin::Sex sex,
                             const MocapModelOptions& options);

MocapRun run_mocap_model(std::shared_ptr<const MocapTrialData> trial, kin::Sex sex,
                         const MocapModelOptions& options = {});

}  // namespace jointload::lowerlimb
