kestrel_gtest(NAME test_planning
  SOURCES
    test_uniform_bspline.cpp
    test_obvp.cpp
  LIBS kestrel_planning)
