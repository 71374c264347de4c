// Preprocessed with illum_core's include path: must not find a pass (tests/CMakeLists.txt,
// Layers.*).
#include "passes/GBufferPass.hpp"
