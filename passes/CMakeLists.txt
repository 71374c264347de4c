# The layers above illum_core, each a target whose include path reaches only what it builds on:
#   illum_passes  the passes (passes/*.cpp): one file pair each, found here, so adding one needs no
#                 edit of this file; they include "passes/..." and the core, never the renderer.
#   illum_engine  the frame's composition and the renderer (passes/render/), over the passes: what
#                 the command line, the tests and the samples link.
file(GLOB ILLUM_PASSES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(illum_passes STATIC ${ILLUM_PASSES})
target_include_directories(illum_passes PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_options(illum_passes PRIVATE -Wall -Wextra)
target_link_libraries(illum_passes PUBLIC illum_core)

add_library(illum_engine STATIC render/FramePaths.cpp render/Renderer.cpp)
target_include_directories(illum_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(illum_engine PRIVATE -Wall -Wextra)
target_link_libraries(illum_engine PUBLIC illum_passes)
