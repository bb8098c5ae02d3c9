# The fieldlens executable: the GUI, the headless renderer and the CLI.
file(GLOB FIELDLENS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(fieldlens ${FIELDLENS_CLI_SOURCES})
target_include_directories(fieldlens PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fieldlens PRIVATE fieldlens_monitor fieldlens_model CLI11::CLI11
                      nlohmann_json::nlohmann_json fieldlens_warnings)
