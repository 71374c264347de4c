// Generated bad glTF input, beyond the shared broken files: each mutation of a valid model is refused
// with an illum::Error that names the file and the fault (never a crash, a std::bad_alloc or a silent
// empty scene). The same files through `illum render` are in CliTest.
#include "scene/SceneFile.hpp"
#include "support/Models.hpp"
#include "support/Hostile.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>

namespace illum::test {
namespace {

TEST(HostileInputTest, EveryGeneratedBadFileIsRefusedByName) {
  const auto cases = hostileGltfCases();
  ASSERT_GE(cases.size(), 10u);
  for (const HostileCase& c : cases) {
    SCOPED_TRACE(c.name);
    try {
      const Scene scene = loadScene(c.file);
      ADD_FAILURE() << c.file << " loaded (" << scene.meshes.size() << " meshes)";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(c.file.filename().string()), std::string::npos) << message;
      EXPECT_NE(message.find(c.fault), std::string::npos) << "expected '" << c.fault << "' in: " << message;
    }
  }
}

// The valid original loads: the failures above come from the mutations alone.
TEST(HostileInputTest, TheUnmutatedModelLoads) {
  EXPECT_FALSE(loadScene(hostileBase()).meshes.empty());
}

}  // namespace
}  // namespace illum::test
