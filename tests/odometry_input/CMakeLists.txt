# ravon::odometry_input: the prior builder on scripted histories, the feed's thread on scripted sources,
# the rig's sources (the simulated DSP through the whole CAN chain) and the wheel trajectory; the pan/tilt
# unit's feed, per-frame extrinsics and the prior through them.
ravon_add_test(odometry_input_prior_tests SOURCES prior_builder_test.cpp wheel_trajectory_test.cpp
               LINKS ravon::odometry_input)
ravon_add_test(odometry_input_feed_tests SOURCES odometry_feed_test.cpp rig_source_test.cpp
               LINKS ravon::odometry_input LABELS threaded)
ravon_add_test(odometry_input_head_tests SOURCES head_feed_test.cpp rig_head_source_test.cpp
               LINKS ravon::odometry_input ravon::mocks_sim LABELS threaded)
