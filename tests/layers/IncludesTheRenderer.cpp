// Preprocessed with illum_passes' include path: must not find the renderer (tests/CMakeLists.txt).
#include "render/Renderer.hpp"
