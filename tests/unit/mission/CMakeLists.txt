kestrel_gtest(NAME test_mission SOURCES flight_record_test.cpp perception_score_test.cpp report_test.cpp
  LIBS kestrel_mission nlohmann_json::nlohmann_json)
