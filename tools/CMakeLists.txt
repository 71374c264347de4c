# What the command line and the viewer decide without a window: tested by illum_unit_tests.
add_library(illum_tools STATIC illum/Arguments.cpp illum/FrameOptions.cpp illum/RenderOptions.cpp illum/Usage.cpp illum/OptionRows.cpp bench/FrameTimes.cpp viewer/Controls.cpp viewer/OrbitCamera.cpp
  viewer/SceneSave.cpp viewer/InputScript.cpp viewer/FileWatch.cpp)
target_include_directories(illum_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(illum_tools PUBLIC illum_engine nlohmann_json::nlohmann_json)
target_compile_options(illum_tools PRIVATE -Wall -Wextra)

add_executable(illum illum/main.cpp illum/RenderCommand.cpp illum/InfoCommand.cpp illum/ReportCommand.cpp
  illum/ViewCommand.cpp illum/BenchCommand.cpp bench/Bench.cpp bench/BenchMarkdown.cpp bench/Machine.cpp bench/PairFloor.cpp bench/ShadowError.cpp viewer/Viewer.cpp viewer/Panel.cpp viewer/CostGraph.cpp
  report/Gallery.cpp report/Scenes.cpp report/Shading.cpp report/Lights.cpp)
target_compile_definitions(illum PRIVATE ILLUM_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  ILLUM_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
# Dear ImGui (Debian's libimgui-dev: the library with its GLFW and OpenGL 3 backends), for the viewer's panel.
target_link_libraries(illum PRIVATE illum_tools PkgConfig::IMGUI)
target_compile_options(illum PRIVATE -Wall -Wextra)
