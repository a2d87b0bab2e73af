# kestrel_evaluation: the judge's record, perception scores (CLEAR-MOT) and report against hand-made
# truth; the simulator-fed map inputs and the voxel truth against a hand-made world.
kestrel_gtest(NAME test_evaluation
  SOURCES flight_record_test.cpp perception_score_test.cpp mot_eval_test.cpp report_test.cpp sim_feed_test.cpp
          truth_track_test.cpp
  LIBS kestrel_evaluation nlohmann_json::nlohmann_json)
