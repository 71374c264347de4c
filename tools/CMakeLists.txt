add_executable(illum illum/main.cpp illum/Arguments.cpp illum/RenderCommand.cpp illum/InfoCommand.cpp)
target_link_libraries(illum PRIVATE illum_engine nlohmann_json::nlohmann_json)
target_compile_options(illum PRIVATE -Wall -Wextra)
