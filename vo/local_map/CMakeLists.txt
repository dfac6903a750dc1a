# ravon::vo_local_map: the local obstacle map (dense stereo, OctoMap, the obstacle grid). Beside the odometry,
# never on it: it links only hal, OpenCV, Eigen and OctoMap (RavonLayerRules.cmake checks).
ravon_add_library(NAME vo_local_map SOURCES
  src/croppable_octree.cpp
  src/dense_stereo.cpp
  src/flow_mask.cpp
  src/ground_surface.cpp
  src/local_mapper.cpp
  src/map_picture.cpp
  src/obstacle_grid.cpp
  src/occupancy_map.cpp
  src/params.cpp)
target_link_libraries(ravon_vo_local_map PUBLIC ravon::hal Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d
  octomap)
