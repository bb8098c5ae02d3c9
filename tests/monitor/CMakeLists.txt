# Tests of monitor/ (filled in with the code they test).

# ---- live monitor client (monitor live helper) ----
add_library(fieldlens_loopback_server STATIC loopback_server.cpp)
target_link_libraries(fieldlens_loopback_server PUBLIC fieldlens_monitor PRIVATE fieldlens_warnings)
target_compile_definitions(fieldlens_loopback_server PUBLIC
                           FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")

add_executable(test_monitor_live
  test_client_commands.cpp
  test_client_transport.cpp
  test_capture_file.cpp
)
target_link_libraries(test_monitor_live PRIVATE fieldlens_loopback_server GTest::gtest_main
                      ZLIB::ZLIB fieldlens_warnings)
gtest_discover_tests(test_monitor_live DISCOVERY_MODE PRE_TEST)
