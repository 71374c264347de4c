find_package(GTest REQUIRED)
include(GoogleTest)

# Real glTF models and broken files live in ../shared/assets (see its README); tests read them in place.
set(ILLUM_ASSETS "${CMAKE_SOURCE_DIR}/../shared/assets" CACHE PATH "shared glTF test assets")
if(NOT EXISTS "${ILLUM_ASSETS}/gltf/Box")
  message(WARNING "illum tests need the shared assets at ${ILLUM_ASSETS} (set ILLUM_ASSETS); the tests that read them will fail")
endif()
# Fails loudly, rather than letting the tests that read the assets fail one by one, when they are absent.
add_test(NAME SharedAssetsPresent COMMAND ${CMAKE_COMMAND} -E cat "${ILLUM_ASSETS}/MANIFEST.tsv")
set_tests_properties(SharedAssetsPresent PROPERTIES PASS_REGULAR_EXPRESSION "gltf/Box")

add_library(illum_test_support STATIC support/GlEnvironment.cpp support/ImageCompare.cpp support/Analytic.cpp support/Models.cpp support/Hostile.cpp support/Cli.cpp support/Files.cpp)
target_include_directories(illum_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(illum_test_support PUBLIC illum_engine GTest::gtest)
target_compile_definitions(illum_test_support PUBLIC
  ILLUM_ASSETS="${ILLUM_ASSETS}" ILLUM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ILLUM_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
  ILLUM_BINARY="$<TARGET_FILE:illum>")

# *Test: no GL context. *GLTest: an OSMesa context per process (GL errors fail the test).
add_executable(illum_unit_tests
  unit/ShadingTest.cpp unit/MaterialTest.cpp unit/PrimitiveBuilderTest.cpp unit/VolumeMeshesTest.cpp
  unit/GltfLoaderTest.cpp unit/BrokenAssetsTest.cpp unit/ShaderLibraryTest.cpp unit/ArgumentsTest.cpp unit/ShapesTest.cpp unit/SunTest.cpp unit/SceneFileTest.cpp
  unit/ControlsTest.cpp unit/FrameNeedsTest.cpp unit/FramePlanTest.cpp unit/HostileInputTest.cpp unit/HostileSceneFileTest.cpp unit/FuzzRegressionTest.cpp unit/OutputFilesTest.cpp
  ${CMAKE_SOURCE_DIR}/tools/illum/Arguments.cpp ${CMAKE_SOURCE_DIR}/tools/viewer/Controls.cpp
  ${CMAKE_SOURCE_DIR}/tools/viewer/OrbitCamera.cpp)
target_include_directories(illum_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools/illum ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(illum_unit_tests PRIVATE illum_test_support GTest::gtest_main)
gtest_discover_tests(illum_unit_tests DISCOVERY_TIMEOUT 60)

add_executable(illum_gl_tests
  gl/AnalyticGLTest.cpp gl/LightVolumeGLTest.cpp gl/DeferredForwardGLTest.cpp gl/ModelsGLTest.cpp
  gl/GoldenGLTest.cpp gl/DebugViewGLTest.cpp gl/GouraudGLTest.cpp gl/LightingTechniquesGLTest.cpp gl/GBufferLayoutGLTest.cpp gl/ContextGLTest.cpp
  gl/ShadingExtremesGLTest.cpp gl/PrecisionGLTest.cpp gl/FrameGLTest.cpp gl/GlMain.cpp)
target_link_libraries(illum_gl_tests PRIVATE illum_test_support GTest::gtest)
gtest_discover_tests(illum_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_executable(illum_cli_tests cli/CliTest.cpp cli/HostileCliTest.cpp)
target_link_libraries(illum_cli_tests PRIVATE illum_test_support GTest::gtest_main)
add_dependencies(illum_cli_tests illum)
gtest_discover_tests(illum_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
