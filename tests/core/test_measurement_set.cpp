// The measurement list: stable ids, phase visibility, and undo/redo of every kind of change
// back to exactly the states it passed through.
#include <gtest/gtest.h>

#include "core/workspace/MeasurementSet.h"

namespace cardio {
namespace {

Measurement distance(double length, std::optional<std::size_t> phase = std::nullopt) {
  Measurement m;
  m.kind = MeasurementKind::Distance;
  m.points = {{0, 0, 0}, {length, 0, 0}};
  m.phase = phase;
  m.view = "axial";
  return m;
}

std::vector<int> ids(const MeasurementSet& set) {
  std::vector<int> out;
  for (const Measurement& m : set.all()) out.push_back(m.id);
  return out;
}

TEST(MeasurementSet, IdsAreStableAndNeverReused) {
  MeasurementSet set;
  EXPECT_EQ(set.add(distance(1)), 1);
  EXPECT_EQ(set.add(distance(2)), 2);
  EXPECT_EQ(set.add(distance(3)), 3);
  set.remove(2);
  EXPECT_EQ(set.add(distance(4)), 4);  // not 2
  EXPECT_EQ(ids(set), (std::vector<int>{1, 3, 4}));
  Measurement moved = *set.find(3);
  moved.points[1] = {9, 9, 9};
  set.update(moved);
  EXPECT_EQ(set.find(3)->points[1], (Vec3{9, 9, 9}));
  EXPECT_EQ(ids(set), (std::vector<int>{1, 3, 4}));  // an update keeps its place
  EXPECT_THROW(set.remove(2), std::out_of_range);
  EXPECT_THROW(set.update(distance(1)), std::out_of_range);  // id 0
  Measurement bad = *set.find(1);
  bad.points.pop_back();
  EXPECT_THROW(set.update(bad), std::invalid_argument);
  EXPECT_EQ(set.find(1)->points.size(), 2u);  // a refused update changes nothing
  EXPECT_THROW(set.add(bad), std::invalid_argument);
  EXPECT_EQ(set.nextId(), 5);
}

TEST(MeasurementSet, VisibleAtPhase) {
  MeasurementSet set;
  set.add(distance(1));     // all phases
  set.add(distance(2, 3));  // phase 3 only
  set.add(distance(3, 0));
  EXPECT_EQ(set.visibleAt(3).size(), 2u);
  EXPECT_EQ(set.visibleAt(3)[1].id, 2);
  EXPECT_EQ(set.visibleAt(0).size(), 2u);
  EXPECT_EQ(set.visibleAt(0)[1].id, 3);
  EXPECT_EQ(set.visibleAt(5).size(), 1u);
}

TEST(MeasurementSet, UndoAndRedoWalkBackThroughEveryState) {
  MeasurementSet set;
  std::vector<std::vector<Measurement>> states{set.all()};
  set.add(distance(1));
  states.push_back(set.all());
  set.add(distance(2));
  states.push_back(set.all());
  set.add(distance(3));
  states.push_back(set.all());
  Measurement m = *set.find(2);
  m.text = "LVOT";
  m.points[0] = {0, 1, 0};
  set.update(m);
  states.push_back(set.all());
  set.remove(1);  // the first: undo must put it back first, not last
  states.push_back(set.all());
  set.remove(3);
  states.push_back(set.all());

  for (std::size_t s = states.size() - 1; s > 0; --s) {
    ASSERT_EQ(set.all(), states[s]) << "state " << s;
    EXPECT_TRUE(set.undo());
  }
  EXPECT_EQ(set.all(), states[0]);
  EXPECT_FALSE(set.undo());
  for (std::size_t s = 1; s < states.size(); ++s) {
    EXPECT_TRUE(set.redo());
    ASSERT_EQ(set.all(), states[s]) << "state " << s;
  }
  EXPECT_FALSE(set.redo());
}

TEST(MeasurementSet, ANewChangeAfterUndoDropsTheRedoSteps) {
  MeasurementSet set;
  set.add(distance(1));
  set.add(distance(2));
  const std::uint64_t before = set.revision();
  EXPECT_TRUE(set.undo());
  EXPECT_GT(set.revision(), before);
  EXPECT_TRUE(set.canRedo());
  EXPECT_EQ(set.add(distance(5)), 3);  // id 2 stays used
  EXPECT_FALSE(set.canRedo());
  EXPECT_EQ(ids(set), (std::vector<int>{1, 3}));
  EXPECT_TRUE(set.undo());
  EXPECT_TRUE(set.undo());
  EXPECT_TRUE(set.all().empty());
}

TEST(MeasurementSet, AssignRestoresAndChecks) {
  MeasurementSet set;
  set.add(distance(1));
  std::vector<Measurement> saved{distance(4), distance(5)};
  saved[0].id = 7;
  saved[1].id = 9;
  set.assign(saved, 12);
  EXPECT_EQ(set.all(), saved);
  EXPECT_FALSE(set.canUndo());
  EXPECT_EQ(set.add(distance(6)), 12);
  saved[1].id = 7;
  EXPECT_THROW(set.assign(saved, 12), std::invalid_argument);  // duplicate id
  saved[1].id = 12;
  EXPECT_THROW(set.assign(saved, 12), std::invalid_argument);  // next id not above
}

}  // namespace
}  // namespace cardio
