#pragma once
// The maps one vehicle keeps (MapSet: the global travel map and one submap per box of its team's task
// area) and the incremental sharing of their occupancy from an explorer to its followers
// (docs/caric-rules.md §16.3: only explorers sense; they send occupied voxels, incrementally, to
// their followers whenever they are in line of sight). Seen-free voxels (VoxelMap::CarveRay) are
// shared the same way, as a second kind of event.
//
// Sharing protocol, go-back-N on a cumulative log:
// - The explorer records, in order, every voxel event (became occupied, was seen free) in any of its
//   maps in a MapShareTracker: log entry n is the n-th event. Each (voxel, event) enters the log once.
// - To a follower it sends a MapUpdate with the log entries [acknowledged, end).
// - The follower applies it (the same insertion rule, so its occupied and interesting voxels match the
//   explorer's) and, if Apply returned true, acknowledges end_entry (in a MapUpdateAck, or a field of a
//   heartbeat). Its acknowledgement is the largest such end_entry.
// Why acknowledgements rather than "what was sent": a planner only infers line of sight from what it
// hears, a link can break between hearing a follower and sending to it, and the simulator drops a
// message that has no link. Resending from the acknowledgement never loses a voxel, and applying a
// voxel twice changes nothing. A strategy that trusts delivery calls Acknowledge(follower,
// update.end_entry) right after sending: then each voxel is sent once.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "map/submap.h"
#include "map/voxel_map.h"

namespace si::map {

constexpr std::uint16_t kGlobalMapId = 0;

// What happened to a voxel: it became occupied (a lidar return), or it was seen free (a ray crossed it).
enum class VoxelEvent : std::uint8_t { kOccupied, kSeenFree };

// A voxel of one of a vehicle's maps: map 0 is the global map, map i >= 1 the i-th submap added.
struct MapVoxel {
  std::uint16_t map_id = kGlobalMapId;
  VoxelIndex voxel;
  VoxelEvent event = VoxelEvent::kOccupied;
  friend bool operator==(const MapVoxel&, const MapVoxel&) = default;
};

class MapSet {
 public:
  // The global map only; `config` must be valid.
  explicit MapSet(const VoxelMapConfig& config);

  // Adds the submap of the next box of the team's task area and returns its id (1, 2, ...). Every
  // member of a team adds the same boxes in the same order, so that their ids agree. A submap only sees
  // the scans inserted after it was added. References to maps stay valid. `axis` is the box axis the
  // team flies (a split part keeps its box's); the two-argument form takes the principal axis.
  std::uint16_t AddSubmap(const OrientedBox& box, int axis, bool reversed);
  std::uint16_t AddSubmap(const OrientedBox& box, bool reversed);

  [[nodiscard]] std::size_t MapCount() const { return 1 + submaps_.size(); }
  [[nodiscard]] const VoxelMap& global() const { return global_; }
  [[nodiscard]] VoxelMap& global() { return global_; }
  // 1 <= id < MapCount().
  [[nodiscard]] const Submap& submap(std::uint16_t id) const;
  [[nodiscard]] Submap& submap(std::uint16_t id);
  // Any map by id (0: the global map); id < MapCount().
  [[nodiscard]] const VoxelMap& map(std::uint16_t id) const;
  [[nodiscard]] VoxelMap& map(std::uint16_t id);

  // A lidar point goes into every map that contains it; the drone filter is applied once. Newly
  // occupied voxels are appended to `newly_occupied` (may be null) point by point, and for each point
  // by ascending map id. points_outside counts the points outside every map.
  ScanInsertStats InsertScan(std::span<const Vec3> points_W, const Vec3& own_position_W,
                             std::span<const Vec3> other_vehicles_W, std::vector<MapVoxel>* newly_occupied);
  // The free space of a scan in map `map_id` only (VoxelMap::CarveRay from the sensor origin to each
  // point; no drone filter: the space before a drone is free too). A ray ending in the same voxel as
  // the previous one is skipped, which can only leave a voxel unseen, never mark one wrongly. Newly seen
  // voxels are appended to `newly_seen` (may be null) as kSeenFree events; returns how many.
  std::size_t CarveScan(std::span<const Vec3> points_W, const Vec3& origin_W, std::uint16_t map_id,
                        std::vector<MapVoxel>* newly_seen);

 private:
  VoxelMapConfig config_;
  VoxelMap global_;
  std::deque<Submap> submaps_;  // a deque: AddSubmap keeps references to earlier submaps valid
};

// Wire sizes: log positions as uint32, map ids as uint16, voxel counts as uint32, voxel indices as
// three int16 (every map is at most kMaxVoxelsPerAxis long).
constexpr std::size_t kMapUpdateHeaderBytes = 4 + 4 + 2;         // begin_entry, end_entry, section count
constexpr std::size_t kMapUpdateSectionHeaderBytes = 2 + 1 + 4;  // map id, event, voxel count
constexpr std::size_t kMapUpdateVoxelBytes = 3 * 2;
constexpr std::size_t kMapUpdateAckBytes = 4;

struct MapUpdateSection {
  std::uint16_t map_id = kGlobalMapId;
  VoxelEvent event = VoxelEvent::kOccupied;
  std::vector<VoxelIndex> voxels;  // in log order
  friend bool operator==(const MapUpdateSection&, const MapUpdateSection&) = default;
};

// Explorer -> follower: the voxel events of log entries [begin_entry, end_entry). A message as it is
// (sim/messages.h): its type name and its size on the wire.
struct MapUpdate {
  static constexpr const char* kTypeName = "map.update";
  std::uint32_t begin_entry = 0;
  std::uint32_t end_entry = 0;
  std::vector<MapUpdateSection> sections;  // ascending (map_id, event), none empty

  [[nodiscard]] std::size_t VoxelCount() const;
  [[nodiscard]] std::size_t EncodedSizeBytes() const;
  // Marks every voxel occupied (MarkOccupied: the insertion rule) or seen (MarkSeen) in the follower's
  // maps, as its section says. Returns false
  // if a section names a map the follower does not have yet (its task area arrived later than the
  // explorer's): the other sections are applied, and the update must not be acknowledged. A voxel
  // outside its map means the two vehicles' map configs differ: SI_CHECK throws.
  [[nodiscard]] bool Apply(MapSet& maps) const;

  friend bool operator==(const MapUpdate&, const MapUpdate&) = default;
};

// Follower -> explorer: "I have applied your log up to here" (a whole update, never part of one).
struct MapUpdateAck {
  static constexpr const char* kTypeName = "map.update_ack";
  std::uint32_t through_entry = 0;
  [[nodiscard]] std::size_t EncodedSizeBytes() const { return kMapUpdateAckBytes; }
};

// The explorer's side: the log of its newly occupied voxels and each follower's acknowledgement.
class MapShareTracker {
 public:
  // Appends what a MapSet::InsertScan reported, in order.
  void Record(std::span<const MapVoxel> newly_occupied);
  [[nodiscard]] std::uint32_t LogSize() const { return static_cast<std::uint32_t>(log_.size()); }

  // The follower's acknowledgement (0 for a follower never heard of).
  [[nodiscard]] std::uint32_t Acknowledged(std::string_view follower) const;
  // Everything the follower has not acknowledged, or nothing if it is up to date.
  [[nodiscard]] std::optional<MapUpdate> MakeUpdate(std::string_view follower) const;
  // Keeps the largest acknowledgement; through_entry <= LogSize() (SI_CHECK).
  void Acknowledge(std::string_view follower, std::uint32_t through_entry);
  // Starts the follower again from nothing (it has joined anew; its next update is the whole log).
  void Forget(std::string_view follower);

 private:
  std::vector<MapVoxel> log_;
  std::map<std::string, std::uint32_t, std::less<>> acknowledged_;  // by follower name
};

}  // namespace si::map
