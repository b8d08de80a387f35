#pragma once
// The explorers' outside-first mapping (docs/caric-rules.md §5, §17.1: the lidar reaches 50 m and
// its servo sweeps the whole sphere): the boxes are grouped into clusters of boxes that lie close
// together, the clusters are shared among the explorers, and each explorer flies a loop around each
// of its clusters' footprints, a few layers high. Everything here follows from the boxes alone, so
// every vehicle computes the same split without a message.

#include <span>
#include <vector>

#include "core/math.h"
#include "world/mesh.h"
#include "world/oriented_box.h"

namespace si::coverage {

// The world-axis bounding box of an oriented box (of its eight corners).
Aabb WorldBounds(const OrientedBox& box);

struct BoxCluster {
  std::vector<int> boxes;  // ascending
  Vec3 min_m = Vec3::Zero();  // world-axis bounding box of its boxes
  Vec3 max_m = Vec3::Zero();
  double area_m2 = 0.0;  // the boxes' surface area: the work it holds
};

// Boxes whose bounding boxes come within `join_distance_m` of each other share a cluster (single
// linkage). Clusters in the order of their first box.
std::vector<BoxCluster> ClusterBoxes(std::span<const OrientedBox> boxes, double join_distance_m);

// Clusters sorted along the wider horizontal axis of their centres and cut into one run per explorer,
// run e holding about weights[e] / sum of the area (a team's share of the work: its size);
// result[e]: explorer e's cluster indices. An explorer gets none only when there are fewer clusters
// than explorers. Weights must be > 0.
std::vector<std::vector<int>> ShareClusters(std::span<const BoxCluster> clusters, std::span<const double> weights);

// The explorers' work: the boxes, each a cluster of its own, shared as ShareClusters does; then each
// explorer's boxes clustered again (join_distance_m). result[e]: explorer e's clusters.
std::vector<std::vector<BoxCluster>> ShareBoxes(std::span<const OrientedBox> boxes, std::span<const double> weights,
                                                double join_distance_m);

// The loop around a cluster: the footprint grown by `distance_m`, eight points a layer (corners and
// edge midpoints, counter-clockwise from the one nearest `from`), layers from `min_altitude_m` up
// every `layer_spacing_m`, the last just above the cluster's top.
std::vector<Vec3> OrbitRoute(const BoxCluster& cluster, double distance_m, double layer_spacing_m,
                             double min_altitude_m, const Vec3& from);

}  // namespace si::coverage
