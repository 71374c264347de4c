cmake_minimum_required(VERSION 3.25)
project(illum VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(ILLUM_BUILD_TESTS "Build the test suite" ON)
# tools/build.sh --sanitize: the whole tree and its tests with AddressSanitizer + UndefinedBehaviorSanitizer.
option(ILLUM_SANITIZE "Build with ASan and UBSan" OFF)
# tools/fuzz.sh: the libFuzzer target tests/fuzz (needs clang).
option(ILLUM_FUZZ "Build the libFuzzer target for scene loading (clang)" OFF)
if(ILLUM_SANITIZE OR ILLUM_FUZZ)
  # Any UB report stops the program, so a test or the fuzzer sees it as a failure.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_library(illum_sanitizer_defaults OBJECT tests/sanitizer/SanitizerDefaults.cpp)
  link_libraries(illum_sanitizer_defaults)
endif()
if(ILLUM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# OpenImageIO's CMake config is broken on Debian 12; its pkg-config file is not.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

include(cmake/Glad.cmake)
include(cmake/EmbedShaders.cmake)

add_subdirectory(engine)
add_subdirectory(tools)
add_subdirectory(samples)

if(ILLUM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ILLUM_FUZZ)
  add_executable(illum_fuzz_scene tests/fuzz/FuzzSceneLoading.cpp)
  target_link_libraries(illum_fuzz_scene PRIVATE illum_engine)
  target_link_options(illum_fuzz_scene PRIVATE -fsanitize=fuzzer)
endif()
