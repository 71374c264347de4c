#include "support/GlEnvironment.hpp"
