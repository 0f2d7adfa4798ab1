#include "ecg/GateScenario.h"

namespace cardio {

const std::vector<GateScenario>& gateScenarios() {
  static const std::string common = ",duration=120,rate=360,seed=7";
  static const std::vector<GateScenario> scenarios{
      {"sinus-40", "synthetic:hr=40" + common},
      {"sinus-60", "synthetic:hr=60" + common},
      {"sinus-72", "synthetic:hr=72" + common},
      {"sinus-120", "synthetic:hr=120" + common},
      {"sinus-180", "synthetic:hr=180" + common},
      {"step-60-90", "synthetic:hr=60,stephr=90,stepat=60" + common, 60.0},
      {"pvc-10", "synthetic:hr=72,pvc=0.1" + common},
      {"af", "synthetic:hr=90,af=1" + common},
      {"noisy-72", "synthetic:hr=72,noise=0.1,wander=0.3" + common},
  };
  return scenarios;
}

}  // namespace cardio
