# Off-screen renderer (issue 5): OpenGL 3.3+ core through OSMesa, PNG through stb_image_write,
# video through an ffmpeg pipe. libOSMesa exports every GL core entry point, so the renderer
# calls them directly (glcorearb.h prototypes) instead of loading pointers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)
find_package(Threads REQUIRED)  # the video writer's thread
file(GLOB BHYDRO_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bhydro_render SHARED ${BHYDRO_RENDER_SOURCES})
target_include_directories(bhydro_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${STB_INCLUDE_DIR})
# The physics core only, never Bullet (bhydro): the renderer draws frame descriptions
# (bhydro_render/frame.h); render_capture/ builds them from a Simulation.
target_link_libraries(bhydro_render PUBLIC bhydro_core PRIVATE PkgConfig::OSMESA Threads::Threads)
target_compile_options(bhydro_render PRIVATE -Wall -Wextra)
