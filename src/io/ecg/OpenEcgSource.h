#pragma once
// EcgSourceFactory with the file reader plugged in: every source spec, `file:` included (ecg
// cannot read files itself; io depends on ecg, not the reverse).
#include <memory>
#include <string>

#include "ecg/EcgSource.h"

namespace cardio {

// Throws std::invalid_argument naming the spec (or the file) and what is wrong.
std::unique_ptr<EcgSource> openEcgSource(const std::string& spec);

}  // namespace cardio
