# text/: UTF-8 repair by maximal subparts, terminal escaping, file names, the JSON writer.
add_executable(text_tests safe_text_test.cpp safe_json_test.cpp)
target_link_libraries(text_tests PRIVATE fieldlens_text GTest::gtest_main fieldlens_warnings)
gtest_discover_tests(text_tests DISCOVERY_MODE PRE_TEST)
