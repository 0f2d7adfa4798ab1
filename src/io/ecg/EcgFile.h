#pragma once
// ECG files: WFDB records (PhysioNet's .hea header + .dat samples, formats 16 and 212) and CSV
// ("time_s,mV" rows, or one mV column). Readers convert to millivolts; errors name the file and
// what is wrong (std::invalid_argument for bad or missing input, std::runtime_error when a file
// cannot be written).
#include <string>

#include "ecg/EcgSignal.h"

namespace cardio {

struct EcgReadOptions {
  // Which lead: a WFDB signal description or a CSV column header (case-insensitive, e.g.
  // "MLII"); empty: the first signal / the first column after the time column.
  std::string lead;
  // CSV without a time column needs it; with one, it must agree with the time column.
  double sampleRateHz = 0;
};

// Dispatches on the extension: .hea (or the .dat next to it) as WFDB, .csv as CSV.
EcgSignal readEcgFile(const std::string& path, const EcgReadOptions& options = {});

// mV = (adc - baseline) / gain, in the units of the signal line (mV, uV or V). Formats 16
// (int16 little-endian) and 212 (two 12-bit samples in three bytes), signals interleaved per
// frame when several share a .dat file; the .dat is looked up next to the header.
EcgSignal readWfdb(const std::string& heaPath, const std::string& lead = "");

// An optional header line (its first cell starting with "time" names a time column), then one
// row per sample: "time_s,mV[,...]", or "mV[,...]" when no header names a time column and the
// file has one column. The sample rate comes from the evenly spaced time column, or from
// options.sampleRateHz.
EcgSignal readEcgCsv(const std::string& path, const EcgReadOptions& options = {});

// Writes heaPath (must end in .hea) and the format-16 .dat beside it, one signal, baseline 0,
// `gainAduPerMv` ADC units per mV (resolution 1/gain mV; samples must fit int16).
void writeWfdb(const EcgSignal& signal, const std::string& heaPath, double gainAduPerMv = 1000);

// Writes "time_s,mV" and one row per sample.
void writeEcgCsv(const EcgSignal& signal, const std::string& path);

}  // namespace cardio
