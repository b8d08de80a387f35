// The explorer's team ledger and the phase table the `caric` planner dispatches by.
#include "caric/caric_team_ledger.h"

#include <gtest/gtest.h>

#include "caric/caric_phases.h"

namespace si::caric {
namespace {

msg::TeamCommand Command(msg::TeamCommand::Kind kind, std::uint32_t box) {
  msg::TeamCommand c;
  c.kind = kind;
  c.box = box;
  return c;
}

TEST(TeamLedger, AnAckClearsOnlyTheCommandItNames) {
  TeamLedger ledger;
  ledger.Command("p1", Command(msg::TeamCommand::Kind::kInspectRegion, 2));
  // An ack of the same kind for another box, or of another kind for this box, is for an older command.
  ledger.Acknowledge("p1", {msg::TeamCommand::Kind::kInspectRegion, 1});
  ledger.Acknowledge("p1", {msg::TeamCommand::Kind::kWaitAtEntry, 2});
  ledger.Acknowledge("p2", {msg::TeamCommand::Kind::kInspectRegion, 2});
  EXPECT_TRUE(ledger.Pending("p1"));
  ledger.Acknowledge("p1", msg::CommandAck::Of(Command(msg::TeamCommand::Kind::kInspectRegion, 2)));
  EXPECT_FALSE(ledger.Pending("p1"));
  EXPECT_TRUE(ledger.pending().empty());
}

TEST(TeamLedger, ANewerCommandReplacesThePendingOne) {
  TeamLedger ledger;
  ledger.Command("p1", Command(msg::TeamCommand::Kind::kWaitAtEntry, 0));
  ledger.Command("p1", Command(msg::TeamCommand::Kind::kNextBox, 1));
  ledger.Acknowledge("p1", {msg::TeamCommand::Kind::kWaitAtEntry, 0});
  ASSERT_TRUE(ledger.Pending("p1"));
  EXPECT_EQ(ledger.pending().at("p1").kind, msg::TeamCommand::Kind::kNextBox);
}

TEST(TeamLedger, DoneCountsForTheBoxReportedLast) {
  TeamLedger ledger;
  EXPECT_FALSE(ledger.Done("p1", 0));
  ledger.ReportDone("p1", 0);
  EXPECT_TRUE(ledger.Done("p1", 0));
  ledger.ReportDone("p1", 1);
  EXPECT_FALSE(ledger.Done("p1", 0));
  EXPECT_TRUE(ledger.Done("p1", 1));
  ledger.ReportDone("p2", -1);  // what the wire may carry: never a box
  EXPECT_FALSE(ledger.Done("p2", 0));
}

TEST(TeamLedger, LostUntilHeardAgainAndTakenOverOncePerBox) {
  TeamLedger ledger;
  ledger.MarkLost("p1");
  EXPECT_TRUE(ledger.Lost("p1"));
  ledger.HeardAgain("p1");
  EXPECT_FALSE(ledger.Lost("p1"));
  EXPECT_FALSE(ledger.TakenOver("p1", 3));
  ledger.MarkTakenOver("p1", 3);
  EXPECT_TRUE(ledger.TakenOver("p1", 3));
  EXPECT_FALSE(ledger.TakenOver("p1", 4));
}

TEST(TeamLedger, QueuedRegionsComeOutInOrder) {
  TeamLedger ledger;
  EXPECT_FALSE(ledger.PopQueuedRegion().has_value());
  ledger.QueueRegion({0, 3});
  ledger.QueueRegion({3, 5});
  EXPECT_EQ(ledger.PopQueuedRegion(), (map::LayerRange{0, 3}));
  EXPECT_EQ(ledger.PopQueuedRegion(), (map::LayerRange{3, 5}));
  EXPECT_FALSE(ledger.PopQueuedRegion().has_value());
}

TEST(CaricPhaseTable, RowIHoldsPhaseIAndEachRoleHasTheHandlersOfItsPhases) {
  const auto& table = CaricPhaseTable();
  for (std::size_t i = 0; i < table.size(); ++i) EXPECT_EQ(static_cast<std::size_t>(table[i].phase), i);
  const auto row = [&](CaricPhase p) { return table[static_cast<std::size_t>(p)]; };
  // Only an explorer explores and delivers; only a photographer waits at the entry.
  EXPECT_NE(row(CaricPhase::kExploreRegion).explorer, nullptr);
  EXPECT_EQ(row(CaricPhase::kExploreRegion).photographer, nullptr);
  EXPECT_NE(row(CaricPhase::kDeliverCommand).explorer, nullptr);
  EXPECT_EQ(row(CaricPhase::kDeliverCommand).photographer, nullptr);
  EXPECT_EQ(row(CaricPhase::kWaitAtEntry).explorer, nullptr);
  EXPECT_NE(row(CaricPhase::kWaitAtEntry).photographer, nullptr);
  for (CaricPhase p : {CaricPhase::kTransfer, CaricPhase::kInspect, CaricPhase::kWaitTeam, CaricPhase::kReturnHome}) {
    EXPECT_NE(row(p).explorer, nullptr) << row(p).name;
    EXPECT_NE(row(p).photographer, nullptr) << row(p).name;
  }
  // Waiting for the assignment and at home, both hold.
  EXPECT_EQ(row(CaricPhase::kHome).explorer, nullptr);
  EXPECT_EQ(row(CaricPhase::kWaitAssignment).photographer, nullptr);
}

}  // namespace
}  // namespace si::caric
