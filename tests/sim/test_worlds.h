#pragma once
// Tiny worlds for the simulator tests, written inline: a ground quad and a wall with interest points.

#include "scenario/scenario.h"

namespace si::sim::testing {

// A 20 m long, 1 m thick, 10 m tall wall along y at x in [10, 11], on a ground quad; interest points on
// its x = 10 face (facing the spawns at x < 10) every 2 m; GCS and two vehicles at x = 0.
inline ScenarioSpec WallSpec() {
  ScenarioSpec spec;
  spec.name = "wall";
  spec.source = "test";
  spec.mesh.AddTriangle(Vec3(-50, -50, 0), Vec3(50, -50, 0), Vec3(50, 50, 0));
  spec.mesh.AddTriangle(Vec3(-50, -50, 0), Vec3(50, 50, 0), Vec3(-50, 50, 0));
  spec.mesh.AddAxisAlignedBox(Vec3(10, -10, 0), Vec3(11, 10, 10));
  OrientedBox box;
  box.center_m = Vec3(10.5, 0, 5);
  box.size_m = Vec3(3, 22, 11);
  spec.boxes.push_back(box);
  std::uint32_t id = 0;
  for (double y = -8; y <= 8; y += 2) {
    for (double z = 1; z <= 9; z += 2) spec.interest_points.push_back({id++, Vec3(10, y, z), -Vec3::UnitX()});
  }
  spec.gcs_position_m = Vec3(0, -3, 0.1);
  spec.vehicles.push_back({"jurong", Role::kExplorer, Vec3(0, 0, 0.1), 0.0});
  spec.vehicles.push_back({"changi", Role::kPhotographer, Vec3(0, 3, 0.1), 0.0});
  spec.time_limit_s = 20;
  spec.r_des_mm_per_px = 2.0;
  return spec;
}

}  // namespace si::sim::testing
