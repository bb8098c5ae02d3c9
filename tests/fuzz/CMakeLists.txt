# Fuzz targets (monitor logs helper). With clang: real libFuzzer over instrumented
# decoder sources, -runs bounded. With other compilers: the same LLVMFuzzerTestOneInput
# behind fuzz_driver_main.cpp (seed corpus + bounded deterministic mutations).
set(FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_executable(fuzz_sexpr_show fuzz_sexpr_show.cpp)
target_link_libraries(fuzz_sexpr_show PRIVATE fieldlens_warnings)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # Compile the decoders into the target so libFuzzer sees their coverage.
  set(M ${PROJECT_SOURCE_DIR}/monitor)
  target_sources(fuzz_sexpr_show PRIVATE ${M}/sexpr.cpp ${M}/show_decoder.cpp ${M}/binary_monitor.cpp
                 ${M}/message_decoder.cpp ${M}/fast_show.cpp ${M}/compact_show.cpp ${M}/timeline.cpp
                 ${M}/show_store.cpp ${M}/packed_show_decoder.cpp
                 ${M}/show_line_tokens.cpp)
  target_include_directories(fuzz_sexpr_show PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_sexpr_show PRIVATE fieldlens_model Threads::Threads)
  target_compile_options(fuzz_sexpr_show PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_sexpr_show PRIVATE -fsanitize=fuzzer,address,undefined)
  # libFuzzer writes new inputs into its first directory: keep that one in the build tree.
  set(FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/fuzz_sexpr_show_corpus)
  file(MAKE_DIRECTORY ${FUZZ_WORK})
  add_test(NAME fuzz_sexpr_show
           COMMAND fuzz_sexpr_show -runs=20000 -max_len=4096 -seed=1 ${FUZZ_WORK} ${FUZZ_CORPUS})
else()
  target_sources(fuzz_sexpr_show PRIVATE fuzz_driver_main.cpp)
  target_link_libraries(fuzz_sexpr_show PRIVATE fieldlens_monitor ZLIB::ZLIB)
  add_test(NAME fuzz_sexpr_show
           COMMAND fuzz_sexpr_show --runs 20000 ${FUZZ_CORPUS}
                   ${FIELDLENS_FIXTURES_DIR}/game4_short_v6.rcg.gz)
endif()

# The binary monitor decoders and the v3 log reader, same scheme. Seeds: records of the
# real v1/v2 captures, read at run time (skipped when the fixtures are absent).
add_executable(fuzz_binary_monitor fuzz_binary_monitor.cpp)
target_link_libraries(fuzz_binary_monitor PRIVATE fieldlens_warnings)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(M ${PROJECT_SOURCE_DIR}/monitor)
  target_sources(fuzz_binary_monitor PRIVATE ${M}/binary_monitor.cpp ${M}/binary_log_reader.cpp
                 ${M}/sexpr.cpp ${M}/show_decoder.cpp ${M}/message_decoder.cpp ${M}/fast_show.cpp
                 ${M}/compact_show.cpp ${M}/timeline.cpp ${M}/show_store.cpp ${M}/packed_show_decoder.cpp
                 ${M}/show_line_tokens.cpp)
  target_include_directories(fuzz_binary_monitor PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_binary_monitor PRIVATE fieldlens_model Threads::Threads)
  target_compile_options(fuzz_binary_monitor PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_binary_monitor PRIVATE -fsanitize=fuzzer,address,undefined)
  set(FUZZ_BINARY_WORK ${CMAKE_CURRENT_BINARY_DIR}/fuzz_binary_monitor_corpus)
  file(MAKE_DIRECTORY ${FUZZ_BINARY_WORK})
  add_test(NAME fuzz_binary_monitor
           COMMAND fuzz_binary_monitor -runs=10000 -max_len=4096 -seed=1 ${FUZZ_BINARY_WORK})
else()
  target_sources(fuzz_binary_monitor PRIVATE fuzz_driver_main.cpp)
  target_link_libraries(fuzz_binary_monitor PRIVATE fieldlens_monitor ZLIB::ZLIB)
  add_test(NAME fuzz_binary_monitor
           COMMAND fuzz_binary_monitor --runs 10000
                   ${FIELDLENS_FIXTURES_DIR}/game1_monitor_v1_first300.bin.gz
                   ${FIELDLENS_FIXTURES_DIR}/game1_monitor_v2_first300.bin.gz)
  set_tests_properties(fuzz_binary_monitor PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The whole `fieldlens info` path (load -> summarize -> JSON dump / text), same scheme.
# Seeds: prefixes of the real logs, read at run time (skipped when the fixtures are absent).
add_executable(fuzz_info fuzz_info.cpp)
target_link_libraries(fuzz_info PRIVATE fieldlens_warnings)
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # Everything the path runs, compiled into the target: the log loader, the summary, the
  # info command's JSON / text and text/.
  get_target_property(FUZZ_MONITOR_SOURCES fieldlens_monitor SOURCES)
  list(TRANSFORM FUZZ_MONITOR_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/monitor/)
  target_sources(fuzz_info PRIVATE ${FUZZ_MONITOR_SOURCES} ${PROJECT_SOURCE_DIR}/text/safe_text.cpp
                 ${PROJECT_SOURCE_DIR}/text/safe_json.cpp ${PROJECT_SOURCE_DIR}/app/cli/info_command.cpp
                 ${PROJECT_SOURCE_DIR}/app/cli/cli_output.cpp)
  target_include_directories(fuzz_info PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_info PRIVATE fieldlens_model Threads::Threads ZLIB::ZLIB PkgConfig::LIBDEFLATE
                        nlohmann_json::nlohmann_json CLI11::CLI11)
  target_compile_options(fuzz_info PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_info PRIVATE -fsanitize=fuzzer,address,undefined)
  set(FUZZ_INFO_WORK ${CMAKE_CURRENT_BINARY_DIR}/fuzz_info_corpus)
  file(MAKE_DIRECTORY ${FUZZ_INFO_WORK})
  add_test(NAME fuzz_info COMMAND fuzz_info -runs=2000 -max_len=200000 -seed=1 ${FUZZ_INFO_WORK} ${FUZZ_CORPUS})
else()
  target_sources(fuzz_info PRIVATE fuzz_driver_main.cpp)
  target_link_libraries(fuzz_info PRIVATE fieldlens_cli ZLIB::ZLIB)
  add_test(NAME fuzz_info
           COMMAND fuzz_info --runs 1200 --log-prefixes ${FIELDLENS_FIXTURES_DIR}/game4_short_v6.rcg.gz
                   ${FIELDLENS_FIXTURES_DIR}/game1_v6.rcg.gz)
  set_tests_properties(fuzz_info PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The agents' debug logs and debug-server messages (agentlog/), same scheme. Seeds: windows of
# the real game5_debug .log / .dcl files, one of each side, read at run time.
set(FUZZ_AGENT_DIR ${FIELDLENS_FIXTURES_DIR}/game5_debug)
foreach(target fuzz_agent_log fuzz_debug_message)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fieldlens_warnings)
  if(target STREQUAL fuzz_agent_log)
    set(seeds ${FUZZ_AGENT_DIR}/HeliosL-10.log.gz ${FUZZ_AGENT_DIR}/HeliosR-1.log.gz)
  else()
    set(seeds ${FUZZ_AGENT_DIR}/HeliosL-10.dcl.gz ${FUZZ_AGENT_DIR}/HeliosR-1.dcl.gz)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    get_target_property(FUZZ_AGENT_SOURCES fieldlens_agentlog SOURCES)
    list(TRANSFORM FUZZ_AGENT_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/agentlog/)
    target_sources(${target} PRIVATE ${FUZZ_AGENT_SOURCES})
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${target} PRIVATE fieldlens_model fieldlens_text Threads::Threads ZLIB::ZLIB)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/${target}_corpus)
    file(MAKE_DIRECTORY ${work})
    add_test(NAME ${target} COMMAND ${target} -runs=20000 -max_len=8192 -seed=1 ${work})
  else()
    target_sources(${target} PRIVATE fuzz_driver_main.cpp)
    target_link_libraries(${target} PRIVATE fieldlens_agentlog ZLIB::ZLIB)
    add_test(NAME ${target} COMMAND ${target} --runs 60000 ${seeds})
    set_tests_properties(${target} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endforeach()
