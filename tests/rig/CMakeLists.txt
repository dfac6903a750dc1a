ravon_add_test(rig_tests SOURCES yaml_section_test.cpp rig_config_test.cpp rig_examples_test.cpp simulated_rig_test.cpp
               map_section_test.cpp head_section_test.cpp sim_head_section_test.cpp
               LINKS ravon::rig)
