#pragma once
// Builds a live ECG source from its spec string (DESIGN.md, command line):
//   synthetic:hr=72,pvc=0.1,seed=3,...[,speed=1|max][,faults]  ECGSYN (SyntheticEcgOptions keys;
//                                                    duration defaults to 300 s for a source)
//   file:PATH[,lead=NAME][,rate=HZ][,speed=1|max][,faults]   a WFDB .hea or CSV record
//                                                    (rate: for a CSV without a time column)
//   serial:DEVICE[,baud=N][,format=openbci|text|trigger][,...]   see SerialEcgSource
//   usb:VID:PID[,timeout=MS]                         see UsbEcgSource
// Faults (synthetic and file): dropout=T:D, burst=T:D, disconnect=T:D (EcgFaultPlan).
// Bad specs throw std::invalid_argument naming the spec and what is wrong.
#include <functional>
#include <memory>
#include <string>

#include "ecg/EcgSignal.h"
#include "ecg/EcgSource.h"

namespace cardio {

// Reads the record at `path` (lead: a signal name, empty for the first; rateHz: the sample
// rate of a CSV without a time column, 0 otherwise). ecg cannot read files itself (io depends
// on ecg), so io's openEcgSource() passes its reader in.
using EcgFileLoader =
    std::function<EcgSignal(const std::string& path, const std::string& lead, double rateHz)>;

class EcgSourceFactory {
 public:
  static constexpr double kSyntheticDurationS = 300;

  static std::unique_ptr<EcgSource> create(const std::string& spec,
                                           const EcgFileLoader& loadFile = {});

 private:
  static std::unique_ptr<EcgSource> synthetic(const std::string& spec, const std::string& args);
  static std::unique_ptr<EcgSource> file(const std::string& spec, const std::string& args,
                                         const EcgFileLoader& loadFile);
  static std::unique_ptr<EcgSource> serial(const std::string& spec, const std::string& args);
  static std::unique_ptr<EcgSource> usb(const std::string& spec, const std::string& args);
};

}  // namespace cardio
