#include "NanOption.h"

namespace cardio {

NanPolicy nanOption(const ArgParser& args) {
  try {
    return parseNanPolicy(args.value("nan", "replace"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

}  // namespace cardio
