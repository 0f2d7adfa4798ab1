#pragma once
// Turns an ECG SOURCE spec into a whole recorded signal, read as fast as possible:
// `synthetic:key=value,...` (SyntheticEcg, with its true R peaks) or `file:PATH` (a WFDB .hea
// or a CSV, EcgFile; no truth). The live sources (serial, USB) stream and are not records.
// Throws std::invalid_argument naming the source and what is wrong.
#include <string>

#include "ecg/EcgSignal.h"

namespace cardio {

EcgSignal loadEcgRecord(const std::string& source);

}  // namespace cardio
