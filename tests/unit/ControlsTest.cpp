// The viewer's keys, as data: each key of the documented key table (kKeyDoc, section kKeySection)
// maps to the action the docs give it and no undocumented key does anything, and each action
// changes the state, the scene or the camera as the docs say. No window needed.
#include "scene/SceneFile.hpp"
#include "support/Files.hpp"
#include "support/Models.hpp"
#include "viewer/Controls.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <map>
#include <regex>
#include <sstream>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace illum::viewer {
namespace {

// Where the key table is documented: the file (under the source tree) and its section's heading.
constexpr const char* kKeyDoc = "docs/usage.md";
constexpr const char* kKeySection = "The viewer";

// What the docs say each key does. `token` is the key as the docs spell it between backticks
// ("arrows" is a plain word); `phrase` is what the same line says it does (keys and their phrases
// in the same order, as in "`,` / `.` | shininess ÷2 / x2"); one action for each key the token
// names.
struct Documented {
  const char* token;
  const char* phrase;
  std::vector<Action> actions;
};
const Documented kDocumented[] = {
    {"1", "Gouraud", {Action::Gouraud}},
    {"2", "Gouraud flat", {Action::GouraudFlat}},
    {"3", "Phong", {Action::Phong}},
    {"4", "Blinn-Phong", {Action::BlinnPhong}},
    {"5", "toon", {Action::Toon}},
    {"Shift+5", "toon specular on/off", {Action::ToggleToonSpecular}},
    {"G", "next", {Action::NextView}},
    {"Shift+G", "previous view", {Action::PreviousView}},
    {"T", "next tone map", {Action::NextToneMap}},
    {"F", "next edge filter", {Action::NextEdgeFilter}},
    {"Shift+F", "next supersampling", {Action::NextSupersample}},
    {"V", "shadows on/off", {Action::ToggleShadows}},
    {"Tab", "select the next light", {Action::NextLight}},
    {"arrows",
     "move it in x, z",
     {Action::LightLeft, Action::LightRight, Action::LightForward, Action::LightBack}},
    {"PageUp", "and y", {Action::LightUp}},
    {"PageDown", "and y", {Action::LightDown}},
    {"+", "its intensity x1.25", {Action::Brighter}},
    {"-", "÷1.25", {Action::Dimmer}},
    {"[", "cone narrower", {Action::NarrowerSpot}},
    {"]", "wider", {Action::WiderSpot}},
    {";", "exponent -1", {Action::LowerExponent}},
    {"'", "+1", {Action::HigherExponent}},
    {",", "shininess ÷2", {Action::LessShiny}},
    {".", "x2", {Action::MoreShiny}},
    {"L", "double", {Action::MoreLights}},
    {"Shift+L", "halve the generated lights", {Action::FewerLights}},
    {"P", "pause the clock", {Action::PauseSun}},
    {"O", "twice as fast", {Action::FasterSun}},
    {"Shift+O", "slow", {Action::SlowerSun}},
    {"W A S D Q E",
     "fly",
     {Action::FlyForward, Action::FlyLeft, Action::FlyBack, Action::FlyRight, Action::FlyDown,
      Action::FlyUp}},
    {"R", "back to the scene's camera", {Action::ResetCamera}},
    {"F1", "the panel on/off", {Action::TogglePanel}},
    {"Ctrl+S", "save the camera and lights", {Action::SaveScene}},
    {"F12", "screenshot", {Action::Screenshot}},
    {"Esc", "quit", {Action::Quit}},
    {"H", "prints the keys", {Action::Help}},  // in the text above the table
};

using Binding = std::pair<int, int>;  // GLFW key, modifier bits
// each key a token names, with the bindings that press it
using Keys = std::vector<std::vector<Binding>>;

std::optional<int> namedKey(const std::string& name) {
  if (name.size() == 1) {
    const char c = name[0];
    if (c >= 'A' && c <= 'Z') return GLFW_KEY_A + (c - 'A');
    if (c >= '0' && c <= '9') return GLFW_KEY_0 + (c - '0');
    static const std::map<char, int> punctuation = {
        {'[', GLFW_KEY_LEFT_BRACKET}, {']', GLFW_KEY_RIGHT_BRACKET}, {';', GLFW_KEY_SEMICOLON},
        {'\'', GLFW_KEY_APOSTROPHE},  {',', GLFW_KEY_COMMA},         {'.', GLFW_KEY_PERIOD},
        {'=', GLFW_KEY_EQUAL},        {'/', GLFW_KEY_SLASH},         {'\\', GLFW_KEY_BACKSLASH},
        {'`', GLFW_KEY_GRAVE_ACCENT}};
    if (const auto it = punctuation.find(c); it != punctuation.end()) return it->second;
  }
  if (std::regex_match(name, std::regex("F([1-9]|1[0-9]|2[0-5])")))
    return GLFW_KEY_F1 + std::stoi(name.substr(1)) - 1;
  static const std::map<std::string, int> named = {{"Tab", GLFW_KEY_TAB},
                                                   {"Esc", GLFW_KEY_ESCAPE},
                                                   {"Enter", GLFW_KEY_ENTER},
                                                   {"Space", GLFW_KEY_SPACE},
                                                   {"Backspace", GLFW_KEY_BACKSPACE},
                                                   {"PageUp", GLFW_KEY_PAGE_UP},
                                                   {"PageDown", GLFW_KEY_PAGE_DOWN},
                                                   {"Home", GLFW_KEY_HOME},
                                                   {"End", GLFW_KEY_END}};
  if (const auto it = named.find(name); it != named.end()) return it->second;
  return std::nullopt;
}

// The keys a documented token names; nullopt for backticked text that is no key (a file name, say).
std::optional<Keys> keysOf(std::string token) {
  if (token == "arrows")
    return Keys{
        {{GLFW_KEY_LEFT, 0}}, {{GLFW_KEY_RIGHT, 0}}, {{GLFW_KEY_UP, 0}}, {{GLFW_KEY_DOWN, 0}}};
  if (token == "+")
    return Keys{{{GLFW_KEY_EQUAL, GLFW_MOD_SHIFT},
                 {GLFW_KEY_KP_ADD, 0}}};  // Shift+= (US layout) or the keypad's
  if (token == "-") return Keys{{{GLFW_KEY_MINUS, 0}, {GLFW_KEY_KP_SUBTRACT, 0}}};
  int mods = 0;
  if (token.rfind("Shift+", 0) == 0) {
    mods = GLFW_MOD_SHIFT;
    token = token.substr(6);
  } else if (token.rfind("Ctrl+", 0) == 0) {
    mods = GLFW_MOD_CONTROL;
    token = token.substr(5);
  }
  Keys keys;
  std::istringstream words(token);
  for (std::string word; words >> word;) {
    const auto key = namedKey(word);
    if (!key) return std::nullopt;
    keys.push_back({{*key, mods}});
  }
  if (keys.empty()) return std::nullopt;
  return keys;
}

// The documented section's lines, and the key tokens of its table (both columns).
struct KeyDoc {
  std::vector<std::string> lines;
  std::vector<std::string> tableKeys;
  int rows = 0;
};

KeyDoc readKeyDoc() {
  KeyDoc doc;
  std::istringstream text(test::contents(std::filesystem::path(ILLUM_SOURCE_DIR) / kKeyDoc));
  bool inside = false;
  const std::regex heading("#+ +(.*)"), backticked("`([^`]+)`");
  for (std::string line; std::getline(text, line);) {
    std::smatch m;
    if (std::regex_match(line, m, heading)) {
      if (inside) break;
      inside = m[1] == kKeySection;
      continue;
    }
    if (!inside) continue;
    doc.lines.push_back(line);
    if (line.rfind("| ", 0) != 0 || line.find("---") != std::string::npos ||
        line == "| keys | action |")
      continue;
    ++doc.rows;
    const std::string keysCell = line.substr(2, line.find(" | ") - 2);
    if (keysCell.find("arrows") != std::string::npos) doc.tableKeys.push_back("arrows");
    for (auto it = std::sregex_iterator(line.begin(), line.end(), backticked);
         it != std::sregex_iterator(); ++it) {
      const std::string token = (*it)[1];
      if (keysOf(token)) {
        doc.tableKeys.push_back(token);
      } else {
        // Backticked text in the keys column must be a key this test can read.
        EXPECT_EQ(keysCell.find("`" + token + "`"), std::string::npos)
            << "the key table names `" << token << "`, no key";
      }
    }
  }
  return doc;
}

// Where the docs say what `d` does: the line, and where on it its token and (after the keys column
// of a table row) its phrase stand.
struct Mention {
  std::size_t line, token, phrase;
};

std::optional<Mention> mentionOf(const KeyDoc& doc, const Documented& d) {
  const std::string token =
      std::string(d.token) == "arrows" ? "arrows" : "`" + std::string(d.token) + "`";
  for (std::size_t i = 0; i < doc.lines.size(); ++i) {
    const std::string& line = doc.lines[i];
    const std::size_t actions = line.rfind("| ", 0) == 0 ? line.find(" | ") : 0;
    if (actions == std::string::npos) continue;
    const std::size_t t = line.find(token), p = line.find(d.phrase, actions);
    if (t != std::string::npos && p != std::string::npos) return Mention{i, t, p};
  }
  return std::nullopt;
}

TEST(ControlsTest, TheDocumentedKeyTableIsWhatTheKeysDo) {
  const KeyDoc doc = readKeyDoc();
  ASSERT_GE(doc.rows, 10) << "no key table under a '" << kKeySection << "' heading in " << kKeyDoc;
  // The docs say what this test expects, keys in the order of what they do, and name no key it does
  // not expect.
  std::vector<std::optional<Mention>> mentions;
  for (const Documented& d : kDocumented) {
    mentions.push_back(mentionOf(doc, d));
    EXPECT_TRUE(mentions.back()) << kKeyDoc << " no longer says that `" << d.token << "` does '"
                                 << d.phrase << "'";
  }
  for (std::size_t a = 0; a < mentions.size(); ++a)
    for (std::size_t b = a + 1; b < mentions.size(); ++b)
      if (mentions[a] && mentions[b] && mentions[a]->line == mentions[b]->line &&
          mentions[a]->phrase != mentions[b]->phrase)
        EXPECT_EQ(mentions[a]->token < mentions[b]->token,
                  mentions[a]->phrase < mentions[b]->phrase)
            << "`" << kDocumented[a].token << "` and `" << kDocumented[b].token
            << "` are documented the other way round";
  for (const std::string& token : doc.tableKeys)
    EXPECT_TRUE(std::any_of(std::begin(kDocumented), std::end(kDocumented),
                            [&](const Documented& d) { return token == d.token; }))
        << kKeyDoc << " documents `" << token << "`, which this test does not know";
  // Each documented key does what the docs say.
  std::map<Binding, Action> documented;
  for (const Documented& d : kDocumented) {
    const Keys keys = *keysOf(d.token);
    ASSERT_EQ(keys.size(), d.actions.size()) << d.token;
    for (std::size_t i = 0; i < keys.size(); ++i)
      for (const Binding& b : keys[i]) {
        documented[b] = d.actions[i];
        EXPECT_EQ(actionFor(b.first, b.second), d.actions[i])
            << "`" << d.token << "` (GLFW key " << b.first << ", mods " << b.second << ")";
      }
  }
  // No undocumented key does anything. Shift is ignored where the docs give only one of a key's two
  // states (Shift+1 is 1; = is the + key unshifted), and so is Ctrl where they give none.
  for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST; ++key)
    for (const int mods : {0, GLFW_MOD_SHIFT, GLFW_MOD_CONTROL}) {
      const auto action = actionFor(key, mods);
      if (!action) continue;
      const auto does = [&](int m) {
        const auto it = documented.find({key, m});
        return it != documented.end() && it->second == *action;
      };
      const bool covered = documented.count({key, mods})
                               ? does(mods)
                               : does(mods ^ GLFW_MOD_SHIFT) || (mods == GLFW_MOD_CONTROL &&
                                                                 (does(0) || does(GLFW_MOD_SHIFT)));
      EXPECT_TRUE(covered) << "GLFW key " << key << " with mods " << mods << " does action "
                           << static_cast<int>(*action) << ", which " << kKeyDoc
                           << " does not document";
    }
}

struct Fixture : ::testing::Test {
  Scene scene = loadScene(test::sample("spots.scene.json"));
  ViewerState state;
  OrbitCamera camera = OrbitCamera::from(*scene.camera, 10.0f);
  void press(Action a) { apply(a, state, scene, camera); }
};

using ControlsActionTest = Fixture;

TEST_F(ControlsActionTest, PathsModelsViewsAndToneMaps) {
  press(Action::Gouraud);
  EXPECT_EQ(state.settings.path, RenderPath::Gouraud);
  press(Action::NextView);  // Gouraud has no G-buffer: albedo .. material are skipped
  EXPECT_EQ(state.settings.view, View::Ambient);
  press(Action::Toon);
  EXPECT_EQ(state.settings.path, RenderPath::Deferred);
  EXPECT_EQ(state.settings.model, ShadingModel::Toon);
  press(Action::ToggleToonSpecular);
  EXPECT_FALSE(state.settings.toonSpecular);
  press(Action::PreviousView);
  EXPECT_EQ(state.settings.view, View::Material);
  press(Action::GouraudFlat);  // a G-buffer view falls back to final on a forward path
  EXPECT_EQ(state.settings.view, View::Final);
  press(Action::NextToneMap);
  EXPECT_EQ(state.settings.tonemap, ToneMap::Reinhard);
}

TEST_F(ControlsActionTest, TheSelectedLightMovesBrightensAndReshapes) {
  press(Action::NextLight);  // light 1: the course's spot (light 0 is the moon)
  ASSERT_EQ(state.light, 1u);
  auto& spot = std::get<SpotLight>(scene.lights[1].kind);
  const glm::vec3 before = spot.position;
  const float intensity = spot.intensity, outer = spot.outerCone, exponent = spot.exponent;
  press(Action::LightRight);
  press(Action::LightUp);
  EXPECT_NEAR(glm::length(spot.position - before - glm::vec3(state.step, state.step, 0)), 0.0f,
              1e-6f);
  press(Action::Brighter);
  EXPECT_FLOAT_EQ(spot.intensity, intensity * 1.25f);
  press(Action::NarrowerSpot);
  EXPECT_NEAR(spot.outerCone, outer - 0.05f, 1e-6f);
  press(Action::HigherExponent);
  EXPECT_FLOAT_EQ(spot.exponent, exponent + 1.0f);
  const float shininess = scene.materials[0].specularExponent();
  press(Action::LessShiny);
  EXPECT_FLOAT_EQ(scene.materials[0].specularExponent(), shininess / 2.0f);
}

TEST_F(ControlsActionTest, GeneratedLightsDoubleAndHalve) {
  scene = loadScene(test::sample("many_lights.scene.json"));
  ASSERT_EQ(scene.lights.size(), 400u);
  press(Action::MoreLights);
  EXPECT_EQ(scene.lights.size(), 800u);
  press(Action::FewerLights);
  press(Action::FewerLights);
  EXPECT_EQ(scene.lights.size(), 200u);
  EXPECT_EQ(scene.animation.orbits.size(), 200u);
}

TEST_F(ControlsActionTest, SunClockAndCamera) {
  press(Action::PauseSun);
  EXPECT_TRUE(state.sunPaused);
  press(Action::FasterSun);
  press(Action::FasterSun);
  press(Action::SlowerSun);
  EXPECT_FLOAT_EQ(state.sunSpeed, 2.0f);
  // 130 presses of O made the clock infinite (a black frame, and "time": null saved): it stops at
  // the panel slider's ends.
  for (int i = 0; i < 130; ++i) press(Action::FasterSun);
  EXPECT_EQ(state.sunSpeed, kFastestClock);
  for (int i = 0; i < 260; ++i) press(Action::SlowerSun);
  EXPECT_EQ(state.sunSpeed, kSlowestClock);
  const glm::vec3 target = camera.target;
  press(Action::FlyUp);
  EXPECT_NEAR(camera.target.y - target.y, state.step, 1e-6f);
  press(Action::ResetCamera);
  press(Action::Screenshot);
  press(Action::Quit);
  EXPECT_TRUE(state.resetCamera && state.screenshot && state.quit);
}

TEST(ControlsOrbitCameraTest, TakesOverTheScenesCameraUnchanged) {
  const Scene scene = loadScene(test::sample("spots.scene.json"));
  const Camera original = *scene.camera;
  const Camera again = OrbitCamera::from(original, 7.0f).camera();
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(glm::length(glm::vec3(again.world[c]) - glm::vec3(original.world[c])), 0.0f, 1e-4f)
        << "column " << c;
}

}  // namespace
}  // namespace illum::viewer
