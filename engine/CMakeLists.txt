# illum_core: the engine below the passes (GL wrappers, scene, GPU data, the frame's machinery).
# Its include path is engine/ and shaders/ alone, so a file here that includes a pass or the
# renderer does not build (passes/CMakeLists.txt holds the layers above).
add_library(illum_core STATIC
  util/Log.cpp util/OutputFiles.cpp
  gl/Buffer.cpp gl/Texture.cpp gl/Framebuffer.cpp gl/Program.cpp gl/RenderState.cpp gl/Debug.cpp
  context/Context.cpp context/OsmesaContext.cpp context/EglContext.cpp context/GlfwWindow.cpp
  scene/Light.cpp scene/DefaultLight.cpp scene/Material.cpp scene/Shapes.cpp scene/Sun.cpp scene/Animation.cpp scene/LightGenerator.cpp scene/JsonReader.cpp scene/SceneFile.cpp scene/Camera.cpp scene/Scene.cpp
  scene/SceneLimits.cpp scene/StrictJson.cpp scene/InputFile.cpp
  scene/GltfAccessor.cpp scene/PrimitiveBuilder.cpp scene/Tangents.cpp scene/GltfExtras.cpp scene/GltfFiles.cpp scene/GltfSchema.cpp scene/GltfConvert.cpp scene/GltfLoader.cpp scene/GltfMesh.cpp scene/GltfAnimation.cpp scene/Keyframes.cpp scene/Pose.cpp
  gpu/ShaderLibrary.cpp gpu/GpuScene.cpp gpu/GpuPoses.cpp gpu/LightList.cpp gpu/VolumeMeshes.cpp
  frame/FrameNeeds.cpp frame/ShaderVariants.cpp frame/ShadowLayout.cpp frame/GBufferLayout.cpp frame/RenderSettings.cpp frame/Resource.cpp frame/FramePlan.cpp frame/FrameResources.cpp frame/FrameContext.cpp
  shading/Visibility.cpp image/Image.cpp image/ImageMetrics.cpp image/EncodedImage.cpp image/Srgb.cpp gpu/SrgbDecode.cpp)

file(GLOB_RECURSE ILLUM_SHADERS CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.frag ${CMAKE_SOURCE_DIR}/shaders/*.comp
  ${CMAKE_SOURCE_DIR}/shaders/*.glsl ${CMAKE_SOURCE_DIR}/shaders/shared/*.h)
illum_embed_shaders(illum_core ${ILLUM_SHADERS})

target_include_directories(illum_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/shaders)
target_compile_options(illum_core PRIVATE -Wall -Wextra)
target_link_libraries(illum_core PUBLIC glad glm::glm TinyGLTF::TinyGLTF fmt::fmt nlohmann_json::nlohmann_json
  PkgConfig::OIIO PkgConfig::OSMESA PkgConfig::EGL PkgConfig::GLFW stb ZLIB::ZLIB)
