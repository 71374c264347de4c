#include "support/GlEnvironment.hpp"

// GL tests have their own main so the one context exists before the first test and is shared by
// all.
int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  illum::test::installGlEnvironment();
  return RUN_ALL_TESTS();
}
