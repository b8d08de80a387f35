#include "caric/caric_messages.h"

namespace si::caric::msg {
namespace {

constexpr std::size_t kFloat = 4;

}  // namespace

std::size_t PositionReport::EncodedSizeBytes() const { return 3 * kFloat + 3 * kFloat + kFloat; }
std::size_t StatusFlag::EncodedSizeBytes() const { return 4 + 8; }
std::size_t RosterReport::EncodedSizeBytes() const { return 1 + 3 * kFloat; }
std::size_t RosterRelay::EncodedSizeBytes() const { return 2 + name.size() + report.EncodedSizeBytes(); }

std::size_t MotionIntent::EncodedSizeBytes() const { return 2 * 3 * kFloat; }
std::size_t TeamCommand::EncodedSizeBytes() const { return 1 + 4 + 4 + 4 + 3 * kFloat; }
std::size_t CommandAck::EncodedSizeBytes() const { return 1 + 4; }

}  // namespace si::caric::msg
