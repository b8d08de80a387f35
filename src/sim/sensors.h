#pragma once
// The sensors of a tick: every explorer's lidar scan and, when the mission enables it, every UAV's
// depth image, delivered to the vehicle's mailbox; every UAV's capture, scored and kept in its own
// record (docs/caric-rules.md §5, §6, §8). Vehicles are sensed in parallel (TBB, in the caller's
// arena); the results do not depend on the number of threads.

namespace si::sim {

struct Model;
struct State;

// The lidar of a tick in two halves. CastLidars casts one scan per alive explorer whose lidar is not
// stopped by a fault (`state.scanned` lists them), from the pose the vehicle has at the start of the
// tick, into the vehicle's scratch; it reads nothing a planner changes, so it may run while the
// planners decide. DeliverLidarScans puts those scans into the vehicles' mailboxes.
void CastLidars(const Model& model, State& state);
void DeliverLidarScans(const Model& model, State& state);

// One depth image per alive UAV (only when the mission's depth camera is enabled).
void RenderDepthImages(const Model& model, State& state);

// One capture per alive UAV, recorded in its best record (the GCS gets it on upload).
void CaptureImages(const Model& model, State& state);

}  // namespace si::sim
