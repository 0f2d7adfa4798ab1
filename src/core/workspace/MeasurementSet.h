#pragma once
// The measurements of a study, with undo and redo of every change. Ids are handed out in
// increasing order and never reused within the set (nor after a reload: the next id is part of
// the workspace), so a measurement keeps its id through updates, undo and redo. The history is
// unbounded for the session (each step holds one measurement before and after) and is not saved.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/workspace/Measurement.h"

namespace cardio {

class MeasurementSet {
 public:
  // Validates it (validateMeasurement), gives it the next id and returns that id.
  int add(Measurement m);
  // Throws std::out_of_range for an unknown id.
  void remove(int id);
  // Replaces the measurement with m.id (a moved point, an edited text); validates it first.
  // Throws std::out_of_range for an unknown id, std::invalid_argument for an invalid one.
  void update(const Measurement& m);
  // Each undoes (redoes) one add, remove or update; false when there is nothing to undo (redo).
  // A change after an undo drops the steps that could have been redone.
  bool undo();
  bool redo();
  bool canUndo() const { return done_ > 0; }
  bool canRedo() const { return done_ < history_.size(); }

  const std::vector<Measurement>& all() const { return items_; }  // in creation order
  const Measurement* find(int id) const;
  std::vector<Measurement> visibleAt(std::size_t phase) const;
  int nextId() const { return nextId_; }
  // Bumped on every change, undo and redo: the workspace saves when it moves.
  std::uint64_t revision() const { return revision_; }

  // Replaces everything (a workspace being restored) and clears the history. Throws
  // std::invalid_argument for an invalid measurement, duplicate ids or nextId not above them.
  void assign(std::vector<Measurement> items, int nextId);

 private:
  struct Step {
    std::optional<Measurement> before, after;  // nullopt: absent (add: before, remove: after)
    std::size_t index;                         // its place in creation order
  };
  std::size_t indexOf(int id) const;  // throws std::out_of_range
  void apply(const std::optional<Measurement>& from, const std::optional<Measurement>& to,
             std::size_t index);
  void record(Step step);

  std::vector<Measurement> items_;
  std::vector<Step> history_;
  std::size_t done_ = 0;  // steps of history_ applied
  int nextId_ = 1;
  std::uint64_t revision_ = 0;
};

}  // namespace cardio
