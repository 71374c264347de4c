#include "support/GlEnvironment.hpp"

#include <memory>

namespace illum::test {

namespace {
std::unique_ptr<Context> g_context;

class Environment : public ::testing::Environment {
public:
  void SetUp() override { g_context = Context::create(Context::Backend::OSMesa); }
  void TearDown() override { g_context.reset(); }
};
}  // namespace

Context& context() { return *g_context; }

void installGlEnvironment() { ::testing::AddGlobalTestEnvironment(new Environment); }

}  // namespace illum::test
