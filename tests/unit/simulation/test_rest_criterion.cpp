// The observable-rate rest criterion (time.equilibrium_rate): relative changes per unit time
// of each cell's pressure, area and contact area between two frames, checked by hand.
#include <gtest/gtest.h>

#include "simulation/rest_criterion.hpp"

namespace activesurf {
namespace {

RestObservables frame(double t, std::vector<double> pressure, std::vector<double> area, std::vector<double> contact) {
  RestObservables o;
  o.time = t;
  for (std::size_t c = 0; c < pressure.size(); ++c) o.ids.push_back(CellId(10 + c));
  o.pressure = std::move(pressure), o.area = std::move(area), o.contact_area = std::move(contact);
  return o;
}

TEST(RestCriterion, FastestRelativeChangeNamesTheObservableAndCell) {
  // Cell 10: pressure 2 -> 2.01 over 0.5: 0.01 / (0.5 * 2.01). Cell 11: area 12 -> 12.12
  // (0.12 / (0.5 * 12.12), larger) and a contact area 0 -> 0.03, relative to the cell's area.
  const RestObservables a = frame(1.0, {2.0, 1.5}, {12.0, 12.0}, {0.0, 0.0});
  const RestObservables b = frame(1.5, {2.01, 1.5}, {12.0, 12.12}, {0.0, 0.03});
  const auto r = fastest_relative_rate(a, b);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->rate, 0.12 / (0.5 * 12.12), 1e-14);
  EXPECT_EQ(r->what, "area of cell 11");
  // Reversed in time order of values (shrinking): the same size of change.
  const auto back = fastest_relative_rate(frame(1.0, {2.01, 1.5}, {12.0, 12.12}, {0.0, 0.03}),
                                          frame(1.5, {2.0, 1.5}, {12.0, 12.0}, {0.0, 0.0}));
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->rate, r->rate, 1e-14);
}

TEST(RestCriterion, ContactAreaIsRelativeToTheCellArea) {
  const auto r = fastest_relative_rate(frame(0, {2.0}, {10.0}, {0.0}), frame(2.0, {2.0}, {10.0}, {0.4}));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->rate, 0.4 / (2.0 * 10.0), 1e-15);
  EXPECT_EQ(r->what, "contact area of cell 10");
}

TEST(RestCriterion, UnchangedStateIsAtRestEvenWithAZeroPressure) {
  const RestObservables a = frame(0, {0.0, 1.0}, {3.0, 4.0}, {0.0, 1.0});
  RestObservables b = a;
  b.time = 1.0;
  const auto r = fastest_relative_rate(a, b);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rate, 0.0);
}

TEST(RestCriterion, FramesOfOtherCellsOrAtOneTimeAreNotCompared) {
  const RestObservables a = frame(0, {2.0, 2.0}, {1.0, 1.0}, {0.0, 0.0});
  RestObservables divided = frame(1.0, {2.0, 2.0, 2.0}, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0});
  EXPECT_FALSE(fastest_relative_rate(a, divided));
  RestObservables renamed = a;
  renamed.time = 1.0;
  renamed.ids[1] = 42;
  EXPECT_FALSE(fastest_relative_rate(a, renamed));
  EXPECT_FALSE(fastest_relative_rate(a, a));
}

}  // namespace
}  // namespace activesurf
