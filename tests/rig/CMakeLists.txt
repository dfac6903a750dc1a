ravon_add_test(rig_tests SOURCES yaml_section_test.cpp LINKS ravon::rig)
