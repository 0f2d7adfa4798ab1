#include "ecg/EcgFaultPlan.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cardio {
namespace {

double parseNumber(const std::string& text, bool& ok) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    ok = used == text.size() && std::isfinite(v);
    return v;
  } catch (const std::exception&) {
    ok = false;
    return 0;
  }
}

}  // namespace

const std::set<std::string>& EcgFaultPlan::keys() {
  static const std::set<std::string> k{"dropout", "burst", "disconnect"};
  return k;
}

EcgFaultPlan EcgFaultPlan::parse(const KeyValueList& kv, const std::string& what) {
  EcgFaultPlan plan;
  plan.dropout_ = windows(kv, "dropout", what);
  plan.burst_ = windows(kv, "burst", what);
  plan.disconnect_ = windows(kv, "disconnect", what);
  return plan;
}

std::vector<EcgFaultPlan::Window> EcgFaultPlan::windows(const KeyValueList& kv,
                                                        const std::string& key,
                                                        const std::string& what) {
  std::vector<Window> out;
  std::istringstream in(kv.text(key, ""));
  std::string item;
  while (std::getline(in, item, ';')) {
    const auto colon = item.find(':');
    bool okStart = false, okLength = false;
    const double start =
        colon == std::string::npos ? 0 : parseNumber(item.substr(0, colon), okStart);
    const double length =
        colon == std::string::npos ? 0 : parseNumber(item.substr(colon + 1), okLength);
    if (!okStart || !okLength || start < 0 || length <= 0)
      throw std::invalid_argument(what + ": " + key +
                                  " expects START:DURATION in seconds (START >= 0, DURATION > "
                                  "0), got '" +
                                  item + "'");
    out.push_back({start, start + length});
  }
  return out;
}

bool EcgFaultPlan::inside(const std::vector<Window>& windows, double t) {
  for (const Window& w : windows)
    if (t >= w.startS && t < w.endS) return true;
  return false;
}

EcgFaultPlan::Fault EcgFaultPlan::at(double t) const {
  if (inside(disconnect_, t)) return Fault::Disconnect;
  if (inside(dropout_, t)) return Fault::Dropout;
  if (inside(burst_, t)) return Fault::Burst;
  return Fault::None;
}

}  // namespace cardio
