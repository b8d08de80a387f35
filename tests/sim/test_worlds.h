#pragma once
// Tiny worlds for the simulator tests, written inline: a ground quad and a wall with interest points.

#include "scenario/scenario.h"

namespace si::sim::testing {

// Adds the 12 triangles of an axis-aligned box [lo, hi].
inline void AddBox(TriangleMesh& mesh, const Vec3& lo, const Vec3& hi) {
  const Vec3 c[8] = {{lo.x(), lo.y(), lo.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()},
                     {lo.x(), hi.y(), lo.z()}, {lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()},
                     {hi.x(), hi.y(), hi.z()}, {lo.x(), hi.y(), hi.z()}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : faces) {
    mesh.AddTriangle(c[f[0]], c[f[1]], c[f[2]]);
    mesh.AddTriangle(c[f[0]], c[f[2]], c[f[3]]);
  }
}

// A 20 m long, 1 m thick, 10 m tall wall along y at x in [10, 11], on a ground quad; interest points on
// its x = 10 face (facing the spawns at x < 10) every 2 m; GCS and two vehicles at x = 0.
inline ScenarioSpec WallSpec() {
  ScenarioSpec spec;
  spec.name = "wall";
  spec.source = "test";
  spec.mesh.AddTriangle(Vec3(-50, -50, 0), Vec3(50, -50, 0), Vec3(50, 50, 0));
  spec.mesh.AddTriangle(Vec3(-50, -50, 0), Vec3(50, 50, 0), Vec3(-50, 50, 0));
  AddBox(spec.mesh, Vec3(10, -10, 0), Vec3(11, 10, 10));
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
