#pragma once
// The local obstacle map's parameters (rig file section `map:`, apps/rig/README.md). Units: metres, seconds,
// pixels of the full-resolution rectified image unless a name says otherwise.
#include "hal/result.hpp"

namespace ravon::local_map {

struct DenseStereoParams {
  // Wider images are reduced to this width before matching, narrower ones are matched as they are. At half
  // of 640 px the depth noise is twice as big, and the obstacles' recall within 10 m of the path fell from
  // 0.70 to 0.50 (track20 seed 1).
  int max_width_px = 640;
  int disparities = 128;     // search range at the reduced resolution, a multiple of 16
  int block_size = 5;        // odd
  int uniqueness = 10;       // StereoSGBM's uniqueness ratio, %
  int speckle_window = 100;  // pixels of the reduced image; 0 keeps speckles
  int speckle_range = 2;
  int stride = 1;           // every stride-th pixel of the reduced image becomes a point
  double max_range_m = 10;  // farther points only clear the free space up to this range
};

struct FlowMaskParams {
  bool enabled = true;
  int margin_px = 24;  // a disc this big is cut out around every wrong-flow track
};

struct OccupancyParams {
  double resolution_m = 0.1;
  double hit_probability = 0.7;
  double miss_probability = 0.4;
  double clamp_min = 0.12;
  double clamp_max = 0.97;
  // A voxel is an obstacle from this probability on, two hits without a miss: one stray match, or a moving
  // thing passing once, is not. Between 0.5 and this it is neither free nor an obstacle.
  double occupied_probability = 0.8;
  double extent_m = 40;        // the map keeps a square this wide around the vehicle
  double height_window_m = 6;  // and this far above and below it
  double prune_every_m = 4;    // the vehicle moves this far between two croppings of the box
};

struct GridParams {
  double cell_m = 0.1;
  double extent_m = 40;
  double min_height_m = 0.2;       // above the local ground: lower is ground roughness
  double max_height_m = 2.0;       // above the local ground: higher passes over the vehicle
  double ground_cell_m = 1.0;      // the ground is estimated on cells this big
  int ground_radius_cells = 2;     // from a plane through this many ground cells on each side
  double ground_outlier_m = 0.15;  // samples above the plane by more are not ground
};

struct LocalMapParams {
  double rate_hz = 3;  // processed frames per second at most; frames in between are skipped
  DenseStereoParams stereo;
  FlowMaskParams mask;
  OccupancyParams occupancy;
  GridParams grid;
};

// Checks every value; the error names the key as in the rig file (e.g. "map.stereo.disparities").
hal::Status validate(const LocalMapParams& params);

}  // namespace ravon::local_map
