// stb_image compiled into the image fuzzer, so that its decoders are instrumented too (Debian's
// libstb is not): the executable's definitions take the place of the shared library's.
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
