# kestrel_evaluation: the judge's record, perception score and report against hand-made truth.
kestrel_gtest(NAME test_evaluation SOURCES flight_record_test.cpp perception_score_test.cpp report_test.cpp
  LIBS kestrel_evaluation nlohmann_json::nlohmann_json)
