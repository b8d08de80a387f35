// Stand-in for octomap_msgs/conversions.h (octomap_msgs is not packaged in Debian 12).
// The CARIC reference baseline includes this header but calls none of its conversion functions
// (nothing in it names octomap_msgs:: or octomap::), so it needs no declarations from it: the header
// only has to exist and bring in the message type, as the real one does.
#ifndef SWARM_INSPECT_OCTOMAP_MSGS_CONVERSIONS_H
#define SWARM_INSPECT_OCTOMAP_MSGS_CONVERSIONS_H

#include <octomap_msgs/Octomap.h>

#endif  // SWARM_INSPECT_OCTOMAP_MSGS_CONVERSIONS_H
