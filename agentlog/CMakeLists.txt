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
  cycle_text_chunk.cpp
  live_debug_store.cpp
  dcl_view_source.cpp
)
target_include_directories(fieldlens_agentlog PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_agentlog PUBLIC fieldlens_model fieldlens_text Threads::Threads
                      PRIVATE ZLIB::ZLIB fieldlens_warnings)

# fieldlens_agentlog_live: the debug server end of --debug_server_connect (a UDP receiver on its
# own thread feeding a LiveDebugStore; the datagrams saved as a capture file). Kept apart so the readers above stay free of sockets.
add_library(fieldlens_agentlog_live STATIC debug_receiver.cpp debug_capture_file.cpp)
target_link_libraries(fieldlens_agentlog_live PUBLIC fieldlens_agentlog fieldlens_monitor PRIVATE ZLIB::ZLIB fieldlens_warnings)
