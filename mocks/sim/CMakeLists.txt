# ravon::mocks_sim: the simulated world (terrain, scenery, drive, disturbers, stereo rig, encoder DSP),
# rendered headless with OpenGL on Mesa's surfaceless EGL.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

ravon_add_library(NAME mocks_sim FOLDER ${PROJECT_SOURCE_DIR}/mocks SOURCES
  clocks.cpp
  config.cpp
  distortion.cpp
  disturbers.cpp
  flow_truth.cpp
  gl_context.cpp
  head.cpp
  obstacle_truth.cpp
  primitives.cpp
  renderer.cpp
  scene.cpp
  sensor.cpp
  stereo_camera.cpp
  terrain.cpp
  textures.cpp
  trajectory.cpp
  wheels.cpp
  world.cpp)
target_link_libraries(ravon_mocks_sim
  PUBLIC ravon::hal Eigen3::Eigen opencv_core
  PRIVATE ravon::can ravon::timesync opencv_imgproc opencv_calib3d OpenGL::OpenGL OpenGL::EGL)
