# fieldlens_agentlog: what librcsc agents write about their own mind (debug logs TEAM-UNUM.log,
# debug-server messages and TEAM-UNUM.dcl), read as untrusted input and turned to the server's
# frame. Depends on fieldlens_model and fieldlens_text only: no GL, no ImGui, no monitor.
add_library(fieldlens_agentlog STATIC
  source_bytes.cpp
  levels.cpp
  read_issue.cpp
  log_line.cpp
  debug_log.cpp
  debug_message.cpp
  agent_frame.cpp
  dcl_file.cpp
  agent_files.cpp
  log_search.cpp
  dcl_view_source.cpp
)
target_include_directories(fieldlens_agentlog PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_agentlog PUBLIC fieldlens_model fieldlens_text Threads::Threads
                      PRIVATE ZLIB::ZLIB fieldlens_warnings)
