#pragma once
// The one way into GL for the whole engine: glad's loader must precede any other GL header.
#include <glad/gl.h>
