# fieldlens_text: making untrusted strings (team names, messages, error text quoting log
# bytes, file names) safe where they leave the program: JSON, the terminal, ImGui, file names.
# No dependency but nlohmann_json, so every layer (monitor/ and up) may link it.
add_library(fieldlens_text STATIC
  safe_text.cpp
  safe_json.cpp
)
target_include_directories(fieldlens_text PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens_text PUBLIC nlohmann_json::nlohmann_json PRIVATE fieldlens_warnings)
