find_package(GTest REQUIRED)
include(GoogleTest)

# The real glTF models and broken files the tests read are in the repository (tests/data, see its README).
# The sweeps over a whole corpus (every model renders, every broken file is listed) are optional: they read
# ILLUM_ASSETS, a folder with gltf/ and broken/ like the project's shared assets, by default
# ../shared/assets where it exists beside the checkout. Without one, those tests skip and say so.
set(ILLUM_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(_illum_assets_default "")
if(IS_DIRECTORY "${CMAKE_SOURCE_DIR}/../shared/assets/gltf")
  get_filename_component(_illum_assets_default "${CMAKE_SOURCE_DIR}/../shared/assets" ABSOLUTE)
endif()
set(ILLUM_ASSETS "${_illum_assets_default}" CACHE PATH "optional glTF corpus for the sweeps (a folder with gltf/ and broken/); empty: the sweeps are skipped")
if(ILLUM_ASSETS)
  if(NOT IS_DIRECTORY "${ILLUM_ASSETS}/gltf" OR NOT IS_DIRECTORY "${ILLUM_ASSETS}/broken")
    message(FATAL_ERROR "ILLUM_ASSETS=${ILLUM_ASSETS} has no gltf/ and broken/ folders (empty it to skip the corpus sweeps)")
  endif()
  message(STATUS "illum tests: corpus sweeps over ${ILLUM_ASSETS}")
else()
  message(STATUS "illum tests: no glTF corpus (no ../shared/assets, ILLUM_ASSETS empty): the corpus sweeps are skipped; "
                 "-DILLUM_ASSETS=/path/to/assets runs them")
endif()

add_library(illum_test_support STATIC support/GlEnvironment.cpp support/ImageCompare.cpp support/Analytic.cpp support/Scenes.cpp support/Models.cpp support/Hostile.cpp support/Cli.cpp support/Files.cpp support/Skinning.cpp)
target_include_directories(illum_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(illum_test_support PUBLIC illum_engine GTest::gtest)
target_compile_definitions(illum_test_support PUBLIC
  ILLUM_ASSETS="${ILLUM_ASSETS}" ILLUM_TEST_DATA="${ILLUM_TEST_DATA}" ILLUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ILLUM_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
  ILLUM_BINARY="$<TARGET_FILE:illum>")

# *Test: no GL context. *GLTest: an OSMesa context per process (GL errors fail the test).
add_executable(illum_unit_tests
  unit/ShadingTest.cpp unit/MaterialTest.cpp unit/PrimitiveBuilderTest.cpp unit/VolumeMeshesTest.cpp
  unit/GltfLoaderTest.cpp unit/BrokenAssetsTest.cpp unit/ShaderLibraryTest.cpp unit/ArgumentsTest.cpp unit/ShapesTest.cpp unit/SunTest.cpp unit/SceneFileTest.cpp unit/DefaultLightTest.cpp unit/TangentsTest.cpp
  unit/ControlsTest.cpp unit/FrameNeedsTest.cpp unit/FramePlanTest.cpp unit/HostileInputTest.cpp unit/HostileSceneFileTest.cpp unit/FuzzRegressionTest.cpp unit/EncodedImageTest.cpp unit/OutputFilesTest.cpp
  unit/FrameOptionsTest.cpp unit/FrameTimesTest.cpp unit/SrgbTest.cpp unit/SceneSaveTest.cpp unit/InputScriptTest.cpp unit/FileWatchTest.cpp unit/AnimationTest.cpp)
target_include_directories(illum_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools/illum)
target_link_libraries(illum_unit_tests PRIVATE illum_test_support illum_tools GTest::gtest_main)
gtest_discover_tests(illum_unit_tests DISCOVERY_TIMEOUT 60)

add_executable(illum_gl_tests
  gl/AnalyticGLTest.cpp gl/LightVolumeGLTest.cpp gl/DeferredForwardGLTest.cpp gl/ModelsGLTest.cpp
  gl/GoldenGLTest.cpp gl/DebugViewGLTest.cpp gl/GouraudGLTest.cpp gl/LightingTechniquesGLTest.cpp gl/GBufferLayoutGLTest.cpp gl/ContextGLTest.cpp
  gl/ShadingExtremesGLTest.cpp gl/PrecisionGLTest.cpp gl/MaterialFeaturesGLTest.cpp gl/TransparencyGLTest.cpp gl/MaterialModelsGLTest.cpp gl/FrameGLTest.cpp gl/ShadowGLTest.cpp gl/AntiAliasingGLTest.cpp gl/ToneMapGLTest.cpp gl/ExposureGLTest.cpp gl/TechniquePrecisionGLTest.cpp gl/TextureFilteringGLTest.cpp gl/AnimationGLTest.cpp gl/GlMain.cpp)
target_link_libraries(illum_gl_tests PRIVATE illum_test_support GTest::gtest)
gtest_discover_tests(illum_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_executable(illum_cli_tests cli/CliTest.cpp cli/UsageCliTest.cpp cli/HostileCliTest.cpp cli/ViewerPanelTest.cpp)
target_link_libraries(illum_cli_tests PRIVATE illum_test_support GTest::gtest_main)
add_dependencies(illum_cli_tests illum)
gtest_discover_tests(illum_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The compare script's arithmetic (tools/bench-compare.sh runs it on real benches).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME BenchCompareTest COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_bench_compare.py
         ${CMAKE_SOURCE_DIR}/tools/bench_compare.py)

# The layers (engine/ < passes/ < passes/render/): an upward include is not found on a lower
# layer's include path, so it cannot build. Each test preprocesses one such include there and
# passes only on that very error.
foreach(layer core:IncludesAPass:passes/GBufferPass.hpp passes:IncludesTheRenderer:render/Renderer.hpp)
  string(REPLACE ":" ";" parts ${layer})
  list(GET parts 0 target)
  list(GET parts 1 source)
  list(GET parts 2 header)
  add_test(NAME Layers.${target}.${source}
           COMMAND ${CMAKE_CXX_COMPILER} -E -x c++ "-I$<JOIN:$<TARGET_PROPERTY:illum_${target},INCLUDE_DIRECTORIES>,;-I>"
                   ${CMAKE_CURRENT_SOURCE_DIR}/layers/${source}.cpp
           COMMAND_EXPAND_LISTS)
  set_tests_properties(Layers.${target}.${source} PROPERTIES PASS_REGULAR_EXPRESSION "${header}: No such file")
endforeach()
