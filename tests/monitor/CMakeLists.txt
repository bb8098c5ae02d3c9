# Tests of monitor/ (filled in with the code they test).

# ---- monitor logs: S-expressions, decoders, timeline, .rcg (monitor logs helper) ----
function(fieldlens_monitor_logs_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fieldlens_monitor GTest::gtest_main ZLIB::ZLIB
                        Threads::Threads fieldlens_warnings)
  target_compile_definitions(${name} PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()
fieldlens_monitor_logs_test(test_rcg_reader test_rcg_reader.cpp test_rcg_scan.cpp)
fieldlens_monitor_logs_test(test_decoder_captures test_decoder_captures.cpp)
fieldlens_monitor_logs_test(test_rcg_writer test_rcg_writer.cpp)
fieldlens_monitor_logs_test(test_sexpr test_sexpr.cpp)
fieldlens_monitor_logs_test(test_timeline test_timeline.cpp)
fieldlens_monitor_logs_test(test_timeline_bound test_timeline_bound.cpp)
fieldlens_monitor_logs_test(test_decoder_fast test_decoder_fast.cpp)
fieldlens_monitor_logs_test(test_rcg_parallel test_rcg_parallel.cpp)
fieldlens_monitor_logs_test(test_piece_crew test_piece_crew.cpp)
fieldlens_monitor_logs_test(test_gzip_whole test_gzip_whole.cpp)
fieldlens_monitor_logs_test(test_binary_monitor test_binary_monitor.cpp)
fieldlens_monitor_logs_test(test_packed_show_decoder test_packed_show_decoder.cpp)
fieldlens_monitor_logs_test(test_show_number_scan test_show_number_scan.cpp)
fieldlens_monitor_logs_test(test_show_line_tokens test_show_line_tokens.cpp)

# ---- live monitor client (monitor live helper) ----
add_library(fieldlens_loopback_server STATIC loopback_server.cpp datagram_peer.cpp)
if(NOT FIELDLENS_SANITIZE)
  target_compile_options(fieldlens_loopback_server PRIVATE -O3)  # the live benchmarks' peer
endif()
target_link_libraries(fieldlens_loopback_server PUBLIC fieldlens_monitor fieldlens_capture_file PRIVATE fieldlens_warnings)
target_compile_definitions(fieldlens_loopback_server PUBLIC
                           FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}")

add_executable(test_monitor_live
  test_client_commands.cpp
  test_client_transport.cpp
  test_client_playback.cpp
  test_client_faults.cpp
  test_client_games.cpp
  test_capture_file.cpp
  test_game_boundary.cpp
)
target_link_libraries(test_monitor_live PRIVATE fieldlens_loopback_server GTest::gtest_main
                      ZLIB::ZLIB fieldlens_warnings)
gtest_discover_tests(test_monitor_live DISCOVERY_MODE PRE_TEST)

# `fieldlens record` run as a process (needs the whole executable, so kept apart).
add_executable(test_client_record test_client_record.cpp)
target_link_libraries(test_client_record PRIVATE fieldlens_loopback_server GTest::gtest_main
                      fieldlens_warnings)
target_compile_definitions(test_client_record PRIVATE FIELDLENS_EXE="$<TARGET_FILE:fieldlens>")
add_dependencies(test_client_record fieldlens)
gtest_discover_tests(test_client_record DISCOVERY_MODE PRE_TEST)

# Binary v3 game logs built from the real v2 capture's records, read back, and `fieldlens info`
# on one (spawns the binary, so kept apart like test_client_record).
add_executable(test_binary_log test_binary_log.cpp)
target_link_libraries(test_binary_log PRIVATE fieldlens_monitor GTest::gtest_main ZLIB::ZLIB
                      nlohmann_json::nlohmann_json fieldlens_warnings)
target_compile_definitions(test_binary_log PRIVATE FIELDLENS_FIXTURES_DIR="${FIELDLENS_FIXTURES_DIR}"
                           FIELDLENS_BINARY="$<TARGET_FILE:fieldlens>")
add_dependencies(test_binary_log fieldlens)
gtest_discover_tests(test_binary_log DISCOVERY_MODE PRE_TEST)
