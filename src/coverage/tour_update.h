#pragma once
// A teammate's side of a re-planned tour: what stays of the views it holds when a newer msg::Tour
// comes in. The explorer planned from the count of views the teammate had done when it last heard it
// (`from_view`); views done since then are kept where they are (they are done) and left out of the new
// remainder, where the plan may still list them.

#include <cstddef>
#include <span>
#include <vector>

#include "coverage/coverage_messages.h"

namespace si::coverage {

// stops[0, done) are done; the explorer's plan keeps stops[0, from_view) and puts `remaining` after
// them. Returns stops[0, max(from_view, done)) followed by `remaining` without any view equal to one of
// stops[from_view, done) (done since the explorer heard; none when from_view >= done). A from_view
// beyond `done` is how new views are appended to all that is held (from_view = stops.size()).
std::vector<msg::Stop> ApplyTour(std::span<const msg::Stop> stops, std::size_t done, std::size_t from_view,
                                 std::span<const msg::Stop> remaining);

bool SameStop(const msg::Stop& a, const msg::Stop& b);

}  // namespace si::coverage
