// Pareto dominance and the non-dominated filter, on points whose front is known by inspection.
#include <gtest/gtest.h>

#include "hdmm/select/objectives.hpp"

namespace hdmm::selection {
namespace {

TEST(Objectives, DominanceIsStrictInOneAndWeakInAll) {
  EXPECT_TRUE(dominates({1, 2}, {1, 3}));
  EXPECT_TRUE(dominates({0, 0}, {1, 1}));
  EXPECT_FALSE(dominates({1, 2}, {1, 2}));  // equal: neither
  EXPECT_FALSE(dominates({0, 3}, {1, 2}));  // a trade-off
  EXPECT_FALSE(dominates({1, 3}, {1, 2}));
}

TEST(Objectives, NonDominatedKeepsTheFrontInOrderAndOneOfEqualPoints) {
  // (3,1), (1,3), (2,2) trade off; (2,3) is dominated by (2,2) and (1,3); (4,4) by all;
  // the second (2,2) equals the first.
  const std::vector<std::vector<double>> p = {{3, 1}, {2, 3}, {1, 3}, {4, 4}, {2, 2}, {2, 2}};
  EXPECT_EQ(nonDominated(p), (std::vector<std::size_t>{0, 2, 4}));
  EXPECT_TRUE(nonDominated({}).empty());
}

TEST(Objectives, KeysRoundTrip) {
  for (const Objective o : kObjectives) {
    Objective back = Objective::Energy;
    ASSERT_TRUE(objectiveFromKey(objectiveKey(o), back));
    EXPECT_EQ(back, o);
  }
  Objective unused = Objective::Energy;
  EXPECT_FALSE(objectiveFromKey("energy", unused));
}

}  // namespace
}  // namespace hdmm::selection
