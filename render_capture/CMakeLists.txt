# The bridge from the physics to the renderer (issue 14): frames captured from a Simulation,
# recorded runs read back (replay), the live and replay clip sources, and the glTF export. The
# renderer (render/) links the physics core only and never sees Bullet or a Simulation; this
# library is where the two meet.
file(GLOB BHYDRO_RENDER_CAPTURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bhydro_render_capture SHARED ${BHYDRO_RENDER_CAPTURE_SOURCES})
target_include_directories(bhydro_render_capture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bhydro_render_capture PUBLIC bhydro_render bhydro PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(bhydro_render_capture PRIVATE -Wall -Wextra)
