# fieldlens_monitor: everything that speaks rcssserver (S-expressions, decoders, UDP
# monitor client, .rcg logs, the game timeline). Depends on fieldlens_model only.
add_library(fieldlens_monitor STATIC
  placeholder.cpp
)
target_include_directories(fieldlens_monitor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_monitor PUBLIC fieldlens_model ZLIB::ZLIB Threads::Threads
                      PRIVATE fieldlens_warnings)
