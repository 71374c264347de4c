add_executable(illum illum/main.cpp illum/Arguments.cpp illum/RenderCommand.cpp illum/RenderOptions.cpp illum/InfoCommand.cpp illum/ReportCommand.cpp
  illum/ViewCommand.cpp illum/BenchCommand.cpp bench/Bench.cpp viewer/Viewer.cpp viewer/Controls.cpp viewer/OrbitCamera.cpp
  report/Gallery.cpp report/Scenes.cpp report/Shading.cpp report/Lights.cpp)
target_include_directories(illum PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(illum PRIVATE ILLUM_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(illum PRIVATE illum_engine nlohmann_json::nlohmann_json)
target_compile_options(illum PRIVATE -Wall -Wextra)
