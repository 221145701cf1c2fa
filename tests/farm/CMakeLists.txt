# farm_test: unit tests (chunks, quoting, scripts, Slurm output parsing, manifest, state), the
# local engine end to end, and the integration test on a real one-node Slurm cluster
# (scripts/slurm-cluster up; Slurm's packages missing is a failure, not a skip).
liondance_test(farm_test PREFIX "farm."
  SOURCES farm_unit_test.cpp farm_local_test.cpp farm_cluster_test.cpp
  LIBS liondance::farm liondance::pipeline nlohmann_json::nlohmann_json)
add_dependencies(farm_test liondance)

# The cluster tests share one Slurm cluster and take a minute or two: one at a time, bounded.
# (Appended after gtest_discover_tests' own include file, so the tests exist by then.)
set(farm_properties "${CMAKE_CURRENT_BINARY_DIR}/farm_test_properties.cmake")
file(WRITE "${farm_properties}"
  "set_tests_properties(farm.FarmCluster.SubmitCancelResubmitAndVerify\n"
  "  farm.FarmCluster.AFailedTaskIsReportedWithItsLog\n"
  "  PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${farm_properties}")
