#include "io/ecg/OpenEcgSource.h"

#include "ecg/EcgSourceFactory.h"
#include "io/ecg/EcgFile.h"

namespace cardio {

std::unique_ptr<EcgSource> openEcgSource(const std::string& spec) {
  return EcgSourceFactory::create(
      spec, [](const std::string& path, const std::string& lead, double rateHz) {
        EcgReadOptions options;
        options.lead = lead;
        options.sampleRateHz = rateHz;
        return readEcgFile(path, options);
      });
}

}  // namespace cardio
