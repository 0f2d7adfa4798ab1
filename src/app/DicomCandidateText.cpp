#include "DicomCandidateText.h"

#include <algorithm>

#include "ArgParser.h"

namespace cardio {

nlohmann::json candidatesJson(const DicomImport& r) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < r.candidates.size(); ++k) {
    const DicomCandidateReport& c = r.candidates[k];
    list.push_back({{"loaded", k == 0},
                    {"series_uids", c.seriesUids},
                    {"series_descriptions", c.seriesDescriptions},
                    {"phases", c.phases},
                    {"images", c.images},
                    {"phase_key", c.key},
                    {"columns", c.columns},
                    {"rows", c.rows}});
  }
  return list;
}

void printCandidates(const DicomImport& r, std::ostream& out) {
  if (r.candidates.size() < 2) return;
  out << "  candidates: " << r.candidates.size() << " (" << r.candidateReason << ")\n";
  for (std::size_t k = 0; k < r.candidates.size(); ++k) {
    const DicomCandidateReport& c = r.candidates[k];
    out << "    " << (k == 0 ? "* " : "  ") << c.phases << " phase(s), " << c.images
        << " image(s), " << c.columns << "x" << c.rows << ", key " << c.key << ", series";
    for (std::size_t i = 0; i < c.seriesUids.size(); ++i)
      out << (i ? ", " : " ") << c.seriesUids[i] << " \"" << c.seriesDescriptions[i] << "\"";
    out << "\n";
  }
}

std::vector<std::string> seriesList(const std::string& option) {
  std::vector<std::string> uids;
  for (std::size_t from = 0; from <= option.size();) {
    const std::size_t comma = std::min(option.find(',', from), option.size());
    const std::string uid = option.substr(from, comma - from);
    if (uid.empty()) throw UsageError("--series: an empty UID in '" + option + "'");
    uids.push_back(uid);
    from = comma + 1;
  }
  return uids;
}

}  // namespace cardio
