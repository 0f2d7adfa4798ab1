#include "core/workspace/MeasurementSet.h"

#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace cardio {

int MeasurementSet::add(Measurement m) {
  validateMeasurement(m);
  m.id = nextId_++;
  record({std::nullopt, m, items_.size()});
  return m.id;
}

void MeasurementSet::remove(int id) {
  const std::size_t index = indexOf(id);
  record({items_[index], std::nullopt, index});
}

void MeasurementSet::update(const Measurement& m) {
  const std::size_t index = indexOf(m.id);
  validateMeasurement(m);
  record({items_[index], m, index});
}

bool MeasurementSet::undo() {
  if (!canUndo()) return false;
  const Step& step = history_[--done_];
  apply(step.after, step.before, step.index);
  return true;
}

bool MeasurementSet::redo() {
  if (!canRedo()) return false;
  const Step& step = history_[done_++];
  apply(step.before, step.after, step.index);
  return true;
}

const Measurement* MeasurementSet::find(int id) const {
  for (const Measurement& m : items_)
    if (m.id == id) return &m;
  return nullptr;
}

std::vector<Measurement> MeasurementSet::visibleAt(std::size_t phase) const {
  std::vector<Measurement> shown;
  for (const Measurement& m : items_)
    if (visibleAtPhase(m, phase)) shown.push_back(m);
  return shown;
}

void MeasurementSet::assign(std::vector<Measurement> items, int nextId) {
  std::set<int> ids;
  for (const Measurement& m : items) {
    validateMeasurement(m);
    if (!ids.insert(m.id).second)
      throw std::invalid_argument("measurement id " + std::to_string(m.id) + " appears twice");
    if (m.id >= nextId)
      throw std::invalid_argument("measurement id " + std::to_string(m.id) +
                                  " is not below the next id " + std::to_string(nextId));
  }
  items_ = std::move(items);
  nextId_ = nextId;
  history_.clear();
  done_ = 0;
  ++revision_;
}

std::size_t MeasurementSet::indexOf(int id) const {
  for (std::size_t i = 0; i < items_.size(); ++i)
    if (items_[i].id == id) return i;
  throw std::out_of_range("no measurement with id " + std::to_string(id));
}

// Takes the set from `from` to `to` at `index` (creation order): an insertion, an erasure or a
// replacement.
void MeasurementSet::apply(const std::optional<Measurement>& from,
                           const std::optional<Measurement>& to, std::size_t index) {
  if (from && to)
    items_[index] = *to;
  else if (to)
    items_.insert(items_.begin() + static_cast<std::ptrdiff_t>(index), *to);
  else
    items_.erase(items_.begin() + static_cast<std::ptrdiff_t>(index));
  ++revision_;
}

void MeasurementSet::record(Step step) {
  history_.resize(done_);  // a new change forgets what could have been redone
  apply(step.before, step.after, step.index);
  history_.push_back(std::move(step));
  ++done_;
}

}  // namespace cardio
