# Tests of agentlog/ on the real game5_debug fixture (every player's .log / .dcl, the debug
# server capture and the game log); they skip when the fixtures are absent.
add_executable(test_agentlog test_agent_fixture.cpp test_agent_frame.cpp test_levels.cpp test_agent_damage.cpp test_agent_truth.cpp agent_fixture.cpp
               test_live_debug_store.cpp dcl_compare.cpp test_debug_receiver.cpp)
target_link_libraries(test_agentlog PRIVATE fieldlens_agentlog_live fieldlens_loopback_server fieldlens_monitor GTest::gtest_main ZLIB::ZLIB
                      fieldlens_warnings)
target_include_directories(test_agentlog PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_agentlog PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
gtest_discover_tests(test_agentlog DISCOVERY_MODE PRE_TEST)
