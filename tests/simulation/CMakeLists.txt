lps_add_gtest(test_simulation
  SOURCES RayCasterTest.cpp LidarSensorModelTest.cpp LidarSweepTest.cpp SequenceSimulatorTest.cpp
  ThingShapesTest.cpp
  LIBS lps_model LABELS unit data)
