// A re-planned tour on the teammate's side (tour_update.h), on hand-made tours.

#include "coverage/tour_update.h"

#include <gtest/gtest.h>

namespace si::coverage {
namespace {

msg::Stop S(double x) { return msg::Stop{Vec3(x, 0, 5), Vec3(x, 5, 5)}; }

std::vector<double> Xs(const std::vector<msg::Stop>& stops) {
  std::vector<double> xs;
  for (const msg::Stop& s : stops) xs.push_back(s.position_m.x());
  return xs;
}

TEST(CoverageTourUpdate, AFreshPlanReplacesWhatIsLeft) {
  const std::vector<msg::Stop> held{S(1), S(2), S(3), S(4)};
  // Two done, heard at two: the rest is the new plan.
  EXPECT_EQ(Xs(ApplyTour(held, 2, 2, std::vector<msg::Stop>{S(9), S(4), S(8)})), (std::vector<double>{1, 2, 9, 4, 8}));
}

TEST(CoverageTourUpdate, ViewsDoneSinceTheExplorerHeardAreNotFlownAgain) {
  const std::vector<msg::Stop> held{S(1), S(2), S(3), S(4)};
  // Heard at one done; three done by the time the tour arrives: 2 and 3 leave the new remainder.
  EXPECT_EQ(Xs(ApplyTour(held, 3, 1, std::vector<msg::Stop>{S(3), S(7), S(2), S(4)})),
            (std::vector<double>{1, 2, 3, 7, 4}));
}

TEST(CoverageTourUpdate, OnlyExactlyTheSameViewCountsAsDone) {
  const std::vector<msg::Stop> held{S(1), S(2)};
  msg::Stop other_target = S(2);
  other_target.target_m.z() += 1.0;  // same place, aimed elsewhere: another view
  EXPECT_EQ(ApplyTour(held, 2, 0, std::vector<msg::Stop>{other_target}).size(), 3U);
}

TEST(CoverageTourUpdate, AFirstTourOnNothingIsTheTour) {
  EXPECT_EQ(Xs(ApplyTour({}, 0, 0, std::vector<msg::Stop>{S(5), S(6)})), (std::vector<double>{5, 6}));
  // A count beyond what is held (never sent by the explorer, but harmless): everything done stays.
  const std::vector<msg::Stop> held{S(1)};
  EXPECT_EQ(Xs(ApplyTour(held, 1, 4, std::vector<msg::Stop>{S(1), S(6)})), (std::vector<double>{1, 1, 6}));
}

TEST(CoverageTourUpdate, AppendingKeepsEverythingHeld) {
  const std::vector<msg::Stop> held{S(1), S(2), S(3)};
  // One done; the explorer appends after all three it handed out.
  EXPECT_EQ(Xs(ApplyTour(held, 1, 3, std::vector<msg::Stop>{S(7)})), (std::vector<double>{1, 2, 3, 7}));
}

}  // namespace
}  // namespace si::coverage
