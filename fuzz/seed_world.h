#pragma once
// The tiny valid world the seed corpora and the scenario fuzz target are made of: a 100 m square
// ground, a 1 x 20 x 10 m wall, one inspection box around it, 45 interest points on its face, and a
// two-vehicle fleet.
#include "scenario/scenario.h"

namespace si::fuzz {

inline ScenarioSpec SeedSpec() {
  ScenarioSpec spec;
  spec.name = "wall";
  spec.source = "fuzz seed";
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

}  // namespace si::fuzz
