#pragma once
// What makes a site hard, measured on a built scenario (issue 25 §2): how close the spawns stand, how
// many spawns and the GCS stand inside a box's ground footprint, how much structure surface lies
// outside every box, how many interest points face other structure, the mesh size, the boxes' ground
// area per second of the time limit, whether boxes overlap, how far the site lies from the origin and
// whether structure blocks the line of sight from the spawns and the GCS to each other and the boxes.
// Definitions are in site_measures.cpp beside each measure.

#include <cstddef>

#include "scenario/scenario.h"

namespace si {

struct SiteMeasures {
  double closest_spawns_m = 0.0;             // smallest horizontal distance between two vehicle spawns
  int spawns_or_gcs_under_box = 0;           // spawns and GCS inside some box's xy footprint
  int spawns_and_gcs = 0;                    // vehicles + 1
  double surface_outside_boxes_share = 0.0;  // of non-ground triangle area above z = 0.3 m
  double hidden_faces_share = 0.0;           // of interest points facing non-ground mesh within 30 m
  std::size_t triangles = 0;                 // the whole mesh, ground included
  double box_area_per_s_m2 = 0.0;            // sum of box footprint areas / time limit
  bool boxes_overlap = false;                // two boxes share a volume (more than touching)
  double centre_distance_m = 0.0;            // horizontal, origin to the centre of the boxes' xy extent
  bool line_of_sight_blocked = false;        // a spawn->GCS or spawn/GCS->box segment meets the mesh
};

SiteMeasures MeasureSite(const Scenario& scenario);

// True if the two oriented boxes overlap by more than margin_m along every separating axis.
bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b, double margin_m = 0.01);

}  // namespace si
