#include "shared/bindings.h"
#include "shared/light_data.h"

layout(std140, binding = BINDING_FRAME) uniform Frame { FrameData frame; };
layout(std430, binding = BINDING_LIGHTS) readonly buffer Lights { GpuLight lights[]; };
