# A small program that embeds the engine (see light_sweep.cpp).
add_executable(illum_light_sweep light_sweep.cpp)
target_link_libraries(illum_light_sweep PRIVATE illum_engine)
