# kestrel_mission: the flight sequence and the component watch against hand-made inputs.
kestrel_gtest(NAME test_mission SOURCES sequencer_test.cpp component_watch_test.cpp LIBS kestrel_mission)
