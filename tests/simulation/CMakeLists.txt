lps_add_gtest(test_simulation
  SOURCES RayCasterTest.cpp LidarSensorModelTest.cpp LidarSweepTest.cpp SequenceSimulatorTest.cpp
  ThingShapesTest.cpp GroundReliefTest.cpp SweepTargetTest.cpp SimulatorRealismTest.cpp
  LIBS lps_model LABELS slow data)
