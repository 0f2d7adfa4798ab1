#include "io/dicom/DicomCandidates.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "core/Vec3.h"
#include "io/dicom/DicomPhaseKey.h"
#include "io/dicom/DicomSameStack.h"

namespace cardio {
namespace {

using Slices = std::vector<const DicomSlice*>;
const std::string kUntagged = "*";

// Each plane joins the first stack whose first plane it matches.
std::vector<Slices> groupStacks(const Slices& slices) {
  std::vector<Slices> stacks;
  for (const DicomSlice* s : slices) {
    const auto it = std::find_if(stacks.begin(), stacks.end(), [&](const Slices& stack) {
      return DicomSameStack::planeDifference(*stack.front(), *s).empty();
    });
    if (it == stacks.end())
      stacks.push_back({s});
    else
      it->push_back(s);
  }
  return stacks;
}

std::string label(double percent) {
  std::ostringstream s;
  s << std::round(percent * 100.0) / 100.0;
  return s.str();
}

// One series of a stack: its planes' positions along the normal per phase label ("*": the
// series carries no phase tag, so it shares every phase).
struct Series {
  Slices slices;
  DicomPhaseAssignment own;  // the phase key of its planes alone
  bool tagged = false;
  std::map<std::string, std::vector<double>> positions;
  std::vector<double> all;
  std::size_t patternCount = 0;  // series of the stack whose description reads alike
};

// Labels for every plane of the stack: from the key all its planes carry, else from the key the
// tagged series carry together, else each series' own.
void labelSeries(std::vector<Series>& series) {
  Slices everything, tagged;
  for (Series& s : series) {
    everything.insert(everything.end(), s.slices.begin(), s.slices.end());
    s.own = DicomPhaseKey::assign(s.slices);
    s.tagged = s.own.key != "none";
    if (s.tagged) tagged.insert(tagged.end(), s.slices.begin(), s.slices.end());
  }
  DicomPhaseAssignment joint = DicomPhaseKey::assign(everything);
  if (joint.key == "none") joint = DicomPhaseKey::assign(tagged);
  std::map<const DicomSlice*, double> percent;
  if (joint.key != "none") {
    const Slices& from = joint.slicePercent.size() == everything.size() ? everything : tagged;
    for (std::size_t i = 0; i < from.size(); ++i) percent[from[i]] = joint.slicePercent[i];
  }
  const Vec3 normal = normalized(cross(series.front().slices.front()->rowDirection,
                                       series.front().slices.front()->columnDirection));
  for (Series& s : series) {
    for (std::size_t i = 0; i < s.slices.size(); ++i) {
      const DicomSlice* p = s.slices[i];
      const auto it = percent.find(p);
      const std::string l =
          !s.tagged ? kUntagged : label(it != percent.end() ? it->second : s.own.slicePercent[i]);
      const double d = dot(p->position, normal);
      s.positions[l].push_back(d);
      s.all.push_back(d);
    }
    for (auto& [l, d] : s.positions) std::sort(d.begin(), d.end());
    std::sort(s.all.begin(), s.all.end());
  }
}

// Whether two sorted position lists hold one position.
bool overlap(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (DicomSameStack::samePosition(a[i], b[j])) return true;
    (a[i] < b[j] ? i : j)++;
  }
  return false;
}

bool conflict(const Series& a, const Series& b) {
  if (!a.tagged || !b.tagged) return overlap(a.all, b.all);
  for (const auto& [l, d] : a.positions) {
    const auto it = b.positions.find(l);
    if (it != b.positions.end() && overlap(d, it->second)) return true;
  }
  return false;
}

// "Cor 0.75 Bv36 3 70%" and "Cor 0.75 Bv36 3 80%" read alike; "... BestDiast 73%" does not.
std::string descriptionPattern(const std::string& description) {
  std::string p;
  for (char c : description)
    if (std::isalpha(static_cast<unsigned char>(c)))
      p += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return p;
}

std::vector<Series> seriesOf(const Slices& stack) {
  std::map<std::string, Series> byUid;
  for (const DicomSlice* s : stack) byUid[s->seriesUid].slices.push_back(s);
  std::vector<Series> series;
  for (auto& [uid, s] : byUid) series.push_back(std::move(s));
  labelSeries(series);
  std::map<std::string, std::size_t> patterns;
  for (const Series& s : series)
    ++patterns[descriptionPattern(s.slices.front()->seriesDescription)];
  for (Series& s : series)
    s.patternCount = patterns[descriptionPattern(s.slices.front()->seriesDescription)];
  // Phase-tagged series first, those holding several phases before single ones, then the larger,
  // the ones described like their siblings, the lower SeriesNumber.
  std::stable_sort(series.begin(), series.end(), [](const Series& a, const Series& b) {
    auto rank = [](const Series& s) {
      return std::make_tuple(!s.tagged, -static_cast<long>(s.positions.size()),
                             -static_cast<long>(s.slices.size()),
                             -static_cast<long>(s.patternCount), s.slices.front()->seriesNumber);
    };
    return rank(a) < rank(b);
  });
  return series;
}

std::size_t phaseCount(const Slices& slices, std::string& key) {
  const DicomPhaseAssignment a = DicomPhaseKey::assign(slices);
  key = a.key;
  std::set<double> phases;
  for (double p : a.slicePercent) phases.insert(std::round(p * 100.0) / 100.0);
  if (phases.count(0.0) && phases.count(100.0)) phases.erase(100.0);
  return phases.size();
}

DicomCandidate candidateOf(const std::vector<const Series*>& members) {
  DicomCandidate c;
  for (const Series* s : members) {
    c.slices.insert(c.slices.end(), s->slices.begin(), s->slices.end());
    c.series.push_back(s->slices.front());
  }
  std::sort(c.series.begin(), c.series.end(), [](const DicomSlice* a, const DicomSlice* b) {
    return std::tie(a->seriesNumber, a->seriesUid) < std::tie(b->seriesNumber, b->seriesUid);
  });
  c.phases = phaseCount(c.slices, c.key);
  return c;
}

// The stack's series, greedily, into candidates none of whose series conflict.
std::vector<DicomCandidate> splitStack(const Slices& stack) {
  const std::vector<Series> series = seriesOf(stack);
  std::vector<std::vector<const Series*>> groups;
  for (const Series& s : series) {
    const auto fits = std::find_if(groups.begin(), groups.end(), [&](const auto& group) {
      return std::none_of(group.begin(), group.end(),
                          [&](const Series* member) { return conflict(*member, s); });
    });
    if (fits == groups.end())
      groups.push_back({&s});
    else
      fits->push_back(&s);
  }
  std::vector<DicomCandidate> out;
  for (const auto& group : groups) out.push_back(candidateOf(group));
  return out;
}

std::string phasesText(const DicomCandidate& c) {
  std::ostringstream s;
  s << c.phases << " phase(s) by " << c.key << ", " << c.slices.size() << " image(s)";
  return s.str();
}

std::string reasonFor(const std::vector<DicomCandidate>& c) {
  if (c.size() < 2) return "";
  const std::size_t tagged =
      std::count_if(c.begin(), c.end(), [](const DicomCandidate& x) { return x.phases > 1; });
  const DicomCandidate &first = c[0], &second = c[1];
  std::ostringstream s;
  s << "taken: " << phasesText(first) << "; ";
  if (first.phases > 1 && tagged == 1)
    s << "the only one of " << c.size() << " candidates with phase tags";
  else if (first.phases > 1 && second.phases < first.phases)
    s << "the most phases of the " << tagged << " candidates with phase tags";
  else if (first.phases > 1 && second.slices.size() < first.slices.size())
    s << "the most images of the " << tagged << " candidates with " << first.phases << " phases";
  else if (first.phases > 1)
    s << "like the next candidate (" << phasesText(second)
      << "): the first by SeriesNumber; choose with --series";
  else if (second.slices.size() < first.slices.size())
    s << "no candidate has phase tags: the one with the most images";
  else
    s << "no candidate has phase tags, the first two are alike: the first by SeriesNumber; choose "
         "with --series";
  return s.str();
}

}  // namespace

DicomCandidateChoice DicomCandidates::find(const std::vector<const DicomSlice*>& slices) {
  DicomCandidateChoice choice;
  const std::vector<Slices> stacks = groupStacks(slices);
  choice.stacks = stacks.size();
  for (const Slices& stack : stacks)
    for (DicomCandidate& c : splitStack(stack)) choice.candidates.push_back(std::move(c));
  std::stable_sort(choice.candidates.begin(), choice.candidates.end(),
                   [](const DicomCandidate& a, const DicomCandidate& b) {
                     auto rank = [](const DicomCandidate& c) {
                       return std::make_tuple(c.phases < 2, -static_cast<long>(c.phases),
                                              -static_cast<long>(c.slices.size()));
                     };
                     return rank(a) < rank(b);
                   });
  choice.reason = reasonFor(choice.candidates);
  return choice;
}

}  // namespace cardio
