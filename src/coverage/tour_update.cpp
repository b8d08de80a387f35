#include "coverage/tour_update.h"

#include <algorithm>

namespace si::coverage {

bool SameStop(const msg::Stop& a, const msg::Stop& b) {
  return a.position_m == b.position_m && a.target_m == b.target_m;
}

std::vector<msg::Stop> ApplyTour(std::span<const msg::Stop> stops, std::size_t done, std::size_t from_view,
                                 std::span<const msg::Stop> remaining) {
  done = std::min(done, stops.size());
  from_view = std::min(from_view, stops.size());
  const std::span<const msg::Stop> done_since = stops.subspan(std::min(from_view, done), done - std::min(from_view, done));
  const std::size_t kept = std::max(from_view, done);
  std::vector<msg::Stop> out(stops.begin(), stops.begin() + static_cast<std::ptrdiff_t>(kept));
  for (const msg::Stop& s : remaining) {
    const bool already = std::any_of(done_since.begin(), done_since.end(), [&](const msg::Stop& d) { return SameStop(d, s); });
    if (!already) out.push_back(s);
  }
  return out;
}

}  // namespace si::coverage
