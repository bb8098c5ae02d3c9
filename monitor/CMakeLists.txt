# fieldlens_monitor: everything that speaks rcssserver (S-expressions, decoders, UDP
# monitor client, .rcg logs, the game timeline). Depends on fieldlens_model only.
add_library(fieldlens_monitor STATIC
  # --- monitor logs: S-expressions, decoders, timeline, .rcg ---
  sexpr.cpp
  show_decoder.cpp
  message_decoder.cpp
  compact_show.cpp
  timeline.cpp
  show_store.cpp
  show_history.cpp
  spill_chunk.cpp
  spill_file.cpp
  rcg_reader.cpp
  rcg_writer.cpp
  log_summary.cpp
  show_cycles.cpp
  mapped_file.cpp
  fast_show.cpp
  log_block_decoder.cpp
  piece_crew.cpp
  gzip_whole.cpp
  binary_monitor.cpp
  binary_log_reader.cpp
  packed_show_decoder.cpp
  show_line_tokens.cpp
  shot_reading.cpp
)
# --- monitor live: append the live client's sources below with target_sources ---

target_include_directories(fieldlens_monitor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_monitor PUBLIC fieldlens_model ZLIB::ZLIB Threads::Threads
                      PRIVATE fieldlens_warnings PkgConfig::LIBDEFLATE)
target_sources(fieldlens_monitor PRIVATE
  udp_socket.cpp
  monitor_commands.cpp
  monitor_client.cpp
  server_probe.cpp
  game_boundary.cpp
  live_games.cpp
)
# Every layer above may make log strings safe for output (text/safe_text.h).
target_link_libraries(fieldlens_monitor PUBLIC fieldlens_text)
