#include "Panel.hpp"

#include "passes/ThumbnailPass.hpp"
#include "render/FramePaths.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/Printable.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace illum::viewer {

namespace {

using cli::FrameOption;

const ImVec4 kErrorColour(1.0f, 0.4f, 0.3f, 1.0f);

// Why the frame lights as it does: what `auto` chose, and from what.
std::string lightingReason(const Scene& scene, const RenderSettings& s, Lighting chosen) {
  if (s.path != RenderPath::Deferred) return "forward paths light every light per pixel/vertex";
  const std::size_t bounded = boundedLights(scene);
  if (lightingFor(s.lighting, bounded) != chosen) return "volumes: the camera is orthographic";
  if (s.lighting != Lighting::Auto) return fmt::format("{}, as asked", toString(chosen));
  return fmt::format("auto: {} for {} point/spot lights (tiles from {})", toString(chosen), bounded,
                     kLlvmpipeCrossovers.tiledFrom);
}

// Coloured text wrapped at the panel's edge: a reload error names a file, a key and the problem.
void wrapped(const ImVec4& colour, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

void showKeys(const std::string& k) {
  if (k.empty()) return;
  ImGui::SameLine();
  ImGui::TextDisabled("%s", k.c_str());
}

const char* lightType(const Light& l) {
  const int t = l.type();
  return t == LIGHT_POINT ? "point" : t == LIGHT_SPOT ? "spot" : "directional";
}

}  // namespace

Panel::Panel(GLFWwindow* window, Renderer::PassClock passClock) : passClock_(passClock) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the viewer writes no files of its own
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0.0f;
  float y = 1.0f;
  glfwGetWindowContentScale(window, &scale_, &y);
  scale_ = std::clamp(scale_, 0.5f, 4.0f);
  ImGui::GetStyle().ScaleAllSizes(scale_);
  io.FontGlobalScale = scale_;
  ImGui_ImplGlfw_InitForOpenGL(window, true);  // chains to the window's own callbacks
  ImGui_ImplOpenGL3_Init("#version 450 core");
}

Panel::~Panel() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool Panel::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Panel::typing() const { return ImGui::GetIO().WantTextInput; }

void Panel::remember(const std::string& name) {
  if (!ImGui::IsItemVisible()) return;  // scrolled out of the panel: nothing to click
  widgets_[name] = {{ImGui::GetItemRectMin().x, ImGui::GetItemRectMin().y},
                    {ImGui::GetItemRectMax().x, ImGui::GetItemRectMax().y}};
}

void Panel::record(std::vector<Renderer::PassTime> passes) { graph_.record(std::move(passes)); }

const std::string& Panel::keys(const std::string& option) {
  auto [it, added] = keys_.try_emplace(option);
  if (added) it->second = keysForOption(option);  // a scan of every key: once per option
  return it->second;
}

const std::string& Panel::keys(Action action) {
  auto [it, added] = actionKeys_.try_emplace(action);
  if (added) it->second = keysFor(action);
  return it->second;
}

void Panel::draw(ViewerState& state, Scene& scene, OrbitCamera& camera, const Renderer& renderer,
                 const FilesStatus& files, const std::optional<InputScript::Pointer>& pointer) {
  if (countPairs_) {  // before ImGui's frame: it renders the scene once more
    try {
      pairs_ = bench::countPairs(scene, renderer.settings(), renderer.lighting());
      pairsOf_ =
          fmt::format("{} {}", toString(renderer.settings().path), toString(renderer.lighting()));
    } catch (const std::exception& e) {  // shaders edited into errors since the frame was built
      pairs_.reset();
      pairsOf_ = e.what();
    }
    countPairs_ = false;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  if (pointer) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(pointer->position.x, pointer->position.y);
    io.MouseDown[0] = pointer->down;
    io.MouseWheel += pointer->wheel;
  }
  ImGui::NewFrame();
  widgets_.clear();
  const float height = static_cast<float>(renderer.settings().height),
              window = static_cast<float>(renderer.settings().width);
  // 360 px at 1280 and content scale 1; never narrower than its widgets need nor wider than 60%
  // of the window (which wins in a window too narrow for both).
  if (share_ == 0.0f) share_ = 360.0f * scale_ / 1280.0f;
  const float narrowest = std::min(240.0f * scale_, 0.6f * window);
  const float width = std::clamp(share_ * window, narrowest, 0.6f * window);
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(width, height));
  ImGui::SetNextWindowSizeConstraints(ImVec2(narrowest, height), ImVec2(0.6f * window, height));
  ImGui::Begin(
      "illum", nullptr,
      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  width_ = ImGui::GetWindowWidth();  // the right edge dragged this frame moves it
  if (width_ != width) share_ = width_ / window;
  widgets_["panel"] = {{0.0f, 0.0f}, {width_, height}};
  widgets_["panel-edge"] = {{width_ - 2.0f, height * 0.5f - 8.0f},
                            {width_ + 2.0f, height * 0.5f + 8.0f}};
  ImGui::TextDisabled("F1 hides this panel, H prints the keys");
  if (files.error) wrapped(kErrorColour, files.message);
  ImGui::PushItemWidth(std::min(150.0f * scale_, 0.45f * width_));
  if (ImGui::CollapsingHeader("G-buffer", ImGuiTreeNodeFlags_DefaultOpen))
    gbufferSection(state, renderer);
  if (ImGui::CollapsingHeader("Frame", ImGuiTreeNodeFlags_DefaultOpen))
    frameSection(state, scene, renderer);
  if (ImGui::CollapsingHeader("Cost", ImGuiTreeNodeFlags_DefaultOpen)) costSection(scene, renderer);
  if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen))
    lightsSection(state, scene, camera);
  if (ImGui::CollapsingHeader("Time", ImGuiTreeNodeFlags_DefaultOpen)) timeSection(state, scene);
  if (ImGui::CollapsingHeader("Files", ImGuiTreeNodeFlags_DefaultOpen)) filesSection(state, files);
  ImGui::PopItemWidth();
  ImGui::End();
  ImGui::Render();
  glViewport(0, 0, renderer.settings().width, renderer.settings().height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void Panel::frameSection(ViewerState& state, const Scene& scene, const Renderer& renderer) {
  RenderSettings& s = state.settings;
  for (const FrameOption& row : cli::frameOptions()) {
    const std::string current = row.get(s), id = std::string(row.label) + "##" + row.option;
    std::optional<std::string> chosen;
    switch (row.kind) {
      case FrameOption::Kind::Choice:
        if (ImGui::BeginCombo(id.c_str(), current.c_str())) {
          for (const auto& choice : row.choices) {
            ImGui::BeginDisabled(!cli::allowed(row, choice, s));
            if (ImGui::Selectable(choice.c_str(), choice == current)) chosen = choice;
            remember(std::string(row.option) + "=" + choice);
            ImGui::EndDisabled();
          }
          ImGui::EndCombo();
        }
        break;
      case FrameOption::Kind::Number: {
        float v = std::strtof(current.c_str(), nullptr);  // as set(): a denormal is a number
        const bool worded = row.word && current == row.word;
        if (row.word) {
          // the row's word as a checkbox; the one worded row is --exposure, whose slider then
          // shows what `auto` measured, and which a click off keeps
          bool on = worded;
          const float measured = worded ? renderer.exposure() : v;  // a read back: once
          if (ImGui::Checkbox((std::string(row.word) + "##" + row.option).c_str(), &on))
            chosen = on ? std::string(row.word) : fmt::format("{}", measured);
          remember(std::string(row.option) + "=" + row.word);
          ImGui::SameLine();
          v = measured;
        }
        ImGui::BeginDisabled(worded);
        if (row.stops) {
          const float lo = std::log2(static_cast<float>(row.sliderMin)),
                      hi = std::log2(static_cast<float>(row.sliderMax));
          float stops = v > 0.0f ? std::clamp(std::log2(v), lo, hi) : lo;
          const std::string shown = fmt::format("%+.2f stops (x{:.4g})", v);
          if (ImGui::DragFloat(id.c_str(), &stops, cli::kStopsPerPixel, lo, hi, shown.c_str(),
                               ImGuiSliderFlags_AlwaysClamp))
            chosen = fmt::format("{}", std::exp2(stops));
        } else if (ImGui::SliderFloat(id.c_str(), &v, static_cast<float>(row.sliderMin),
                                      static_cast<float>(row.sliderMax), "%.4g",
                                      ImGuiSliderFlags_Logarithmic)) {
          chosen = fmt::format("{}", v);  // typed (Ctrl+click) past the slider: the row decides
        }
        ImGui::EndDisabled();
        break;
      }
      case FrameOption::Kind::Flag: {
        bool on = current == "on";
        if (ImGui::Checkbox(id.c_str(), &on)) chosen = on ? "on" : "off";
        break;
      }
    }
    remember(row.option);
    showKeys(keys(row.option));
    if (chosen) try {
        cli::apply({row.option, *chosen}, s);
        log::debug("panel: {} {}", row.option, *chosen);  // the command line of what is shown
      } catch (const UsageError& e) {  // a value typed past the option's range (Ctrl+click)
        log::warn("panel: {}", e.what());
      }
    if (row.option == std::string_view("--lighting"))
      ImGui::TextWrapped("  %s",
                         lightingReason(scene, renderer.settings(), renderer.lighting()).c_str());
  }
  const GBufferLayout& layout = renderer.layout();
  std::string channels;
  for (const auto& c : layout.channels) channels += (channels.empty() ? "" : ", ") + c.name;
  if (renderer.settings().path == RenderPath::Deferred)
    ImGui::TextWrapped("G-buffer (%s): %s + depth", s.fullGBuffer ? "full" : "derived",
                       channels.c_str());
}

void Panel::costSection(const Scene& scene, const Renderer& renderer) {
  graph_.draw(ImGui::GetContentRegionAvail().x, passClock_ == Renderer::PassClock::Finish
                                                    ? "glFinish around each pass"
                                                    : "GL timer queries");
  const RenderSettings& s = renderer.settings();
  ImGui::Text("G-buffer %d B/px   targets %.1f MiB",
              s.path == RenderPath::Deferred ? renderer.layout().bytesPerPixel() : 0,
              static_cast<double>(renderer.resources().bytes()) / (1 << 20));
  ImGui::Text("%zu lights, %zu triangles", scene.lights.size(), scene.triangleCount());
  if (ImGui::Button("count pixel-light pairs")) countPairs_ = true;
  remember("count-pairs");
  if (pairs_)
    ImGui::TextWrapped("%.0f pairs shaded, %.0f lit (%s)", pairs_->shaded, pairs_->reached,
                       pairsOf_.c_str());
  else if (!pairsOf_.empty())
    wrapped(kErrorColour, pairsOf_);
}

void Panel::gbufferSection(ViewerState& state, const Renderer& renderer) {
  RenderSettings& s = state.settings;
  if (s.path != RenderPath::Deferred || !renderer.resources().has(resource::kThumbnails)) {
    ImGui::TextDisabled("the G-buffer is the deferred path's (keys 3, 4, 5)");
    return;
  }
  // the strip is the frame's size: the output's times --supersample
  const auto& texture = renderer.resources().texture(resource::kThumbnails);
  const float W = static_cast<float>(texture.width()), H = static_cast<float>(texture.height());
  // three columns of image buttons, each with its frame padding, and the spacing between them
  const ImGuiStyle& style = ImGui::GetStyle();
  const float thumbWidth =
      (ImGui::GetContentRegionAvail().x - 2.0f * style.ItemSpacing.x - 12.0f * scale_) / 3.0f;
  const float thumbHeight = thumbWidth * H / W;
  for (std::size_t i = 0; i < ThumbnailPass::kViews.size(); ++i) {
    const auto t = ThumbnailPass::tile(i, texture.width(), texture.height());
    const View view = ThumbnailPass::kViews[i];
    if (i % 3) ImGui::SameLine();
    ImGui::PushID(static_cast<int>(i));
    ImGui::PushStyleColor(ImGuiCol_Button, view == s.view ? ImVec4(0.9f, 0.6f, 0.1f, 1.0f)
                                                          : ImVec4(0.2f, 0.2f, 0.2f, 1.0f));
    // GL's rows go up, ImGui's down
    if (ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture.id())),
                           ImVec2(thumbWidth, thumbHeight), ImVec2(t.x / W, (t.y + t.height) / H),
                           ImVec2((t.x + t.width) / W, t.y / H), static_cast<int>(2 * scale_)))
      cli::apply({"--view", view == s.view ? "final" : toString(view)}, s);
    ImGui::PopStyleColor();
    ImGui::PopID();
    ImGui::GetWindowDrawList()->AddText(
        ImVec2(ImGui::GetItemRectMin().x + 4, ImGui::GetItemRectMin().y + 2),
        IM_COL32(255, 255, 255, 230), toString(view));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: click for the main view", toString(view));
    remember(std::string("thumbnail:") + toString(view));
  }
  ImGui::SameLine();
  ImGui::BeginGroup();  // the views that are no channel, and the keys that step through them all
  for (const View view : {View::Final, View::LightCount}) {
    if (ImGui::Button(toString(view), ImVec2(thumbWidth, 0)))
      cli::apply({"--view", toString(view)}, s);
    remember(std::string("thumbnail:") + toString(view));
  }
  ImGui::TextDisabled("%s", keys("--view").c_str());
  ImGui::EndGroup();
}

void Panel::lightsSection(ViewerState& state, Scene& scene, OrbitCamera& camera) {
  const auto key = [&](Action a, const char* label) {
    ImGui::SameLine();
    if (ImGui::SmallButton(label)) apply(a, state, scene, camera);
    remember(label);
  };
  ImGui::Text("%zu lights, %zu generated", scene.lights.size(),
              scene.lights.size() - std::min(scene.fixedLights, scene.lights.size()));
  if (!scene.generators.empty()) {
    key(Action::FewerLights, "halve");
    key(Action::MoreLights, "double");
    showKeys(keys(Action::MoreLights));
  }
  if (ImGui::BeginListBox("##lights", ImVec2(ImGui::GetContentRegionAvail().x,
                                             5 * ImGui::GetTextLineHeightWithSpacing()))) {
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(scene.lights.size()));
    while (clipper.Step())
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const Light& l = scene.lights[static_cast<std::size_t>(i)];
        const std::string label = fmt::format("{:4} {} ({})", i, l.name, lightType(l));
        if (ImGui::Selectable(label.c_str(), state.light == static_cast<std::size_t>(i)))
          state.light = static_cast<std::size_t>(i);
        remember(fmt::format("light:{}", i));
      }
    ImGui::EndListBox();
  }
  if (state.light < scene.lights.size()) {
    ImGui::TextDisabled("Tab selects the next; arrows, PageUp/Down move it");
    const std::size_t index = state.light;
    bool edited = false;
    const auto edit = [&](bool changed) { edited |= changed; };
    std::visit(
        [&](auto& l) {
          edit(ImGui::ColorEdit3("colour", &l.color.x, ImGuiColorEditFlags_Float));
          remember("colour");
          edit(ImGui::SliderFloat("intensity", &l.intensity, 1e-3f, 1e5f, "%.4g",
                                  ImGuiSliderFlags_Logarithmic));
          remember("intensity");
          showKeys("+, -");
          if constexpr (requires { l.position; }) {
            glm::vec3 p = l.position;
            if (ImGui::DragFloat3("position", &p.x, state.step))
              moveLight(scene, index, p - l.position);
            remember("position");
            if (l.range) {
              ImGui::SliderFloat("range", &*l.range, 1e-3f, 1e4f, "%.4g",
                                 ImGuiSliderFlags_Logarithmic);
              remember("range");
            } else {
              ImGui::TextDisabled("range %.3g (from the cutoff)",
                                  l.effectiveRange(state.settings.cutoff));
            }
          }
          if constexpr (requires { l.direction; }) {
            glm::vec3 d = l.direction;
            if (ImGui::DragFloat3("direction", &d.x, 0.01f) && glm::length(d) > 1e-6f &&
                std::isfinite(glm::length(d)))
              l.direction = glm::normalize(d);
            remember("direction");
          }
          if constexpr (requires { l.outerCone; }) {
            float outer = l.outerCone;
            if (ImGui::SliderAngle("outer cone", &outer, 1.0f, 90.0f)) setOuterCone(l, outer);
            remember("outer-cone");
            showKeys("[, ]");
            edit(ImGui::SliderAngle("inner cone", &l.innerCone, 0.0f, glm::degrees(l.outerCone)));
            remember("inner-cone");
            edit(ImGui::SliderFloat("exponent", &l.exponent, 0.0f, 128.0f, "%.0f"));
            remember("exponent");
            showKeys(";, '");
          }
        },
        scene.lights[index].kind);
    // The renderer rebuilds its frame when the casting lights change (a ShadowPass, or none).
    ImGui::Checkbox("casts shadows", &scene.lights[index].castShadows);
    remember("casts-shadows");
    if (edited) keepInRange(scene.lights[index]);
  }
}

// The scene's clock: the sun's time of day, the glTF animations that play and where they are, the
// clock's speed and its pause.
void Panel::timeSection(ViewerState& state, Scene& scene) {
  if (scene.animation.sun) {
    const float period = scene.animation.sun->period;
    float day = std::fmod(state.time, period);
    if (day < 0.0f) day += period;
    if (ImGui::SliderFloat("time of day", &day, 0.0f, period, "%.2f s",
                           ImGuiSliderFlags_AlwaysClamp))
      state.time = std::floor(state.time / period) * period + day;
    remember("time-of-day");
  } else {
    ImGui::Text("time %.2f s", state.time);
  }
  animationRows(state, scene);
  ImGui::SliderFloat("clock speed", &state.sunSpeed, kSlowestClock, kFastestClock, "x%.3g",
                     ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  remember("clock-speed");
  showKeys("O, Shift+O");
  ImGui::Checkbox("paused", &state.sunPaused);
  remember("paused");
  showKeys(keys(Action::PauseSun));
}

void Panel::animationRows(ViewerState& state, Scene& scene) {
  auto& animation = scene.animation;
  if (animation.clips.empty()) return;
  const auto playing = [&](std::size_t i) { return animation.playing[i]; };
  std::size_t count = 0, first = 0;
  double longest = 0.0;
  for (std::size_t i = animation.clips.size(); i-- > 0;)
    if (playing(i)) ++count, first = i, longest = std::max(longest, animation.clips[i].duration);
  // what --animation would say: all, none, or the one index playing
  const std::string current = count == animation.clips.size() ? "all"
                              : count == 0                    ? "none"
                                                              : std::to_string(first);
  const auto label = [&](const std::string& choice) {
    return choice == "all" || choice == "none"
               ? choice
               : choice + " " + excerpt(animation.clips[std::stoul(choice)].name, 40);
  };
  if (ImGui::BeginCombo("animation", label(current).c_str())) {
    std::vector<std::string> choices{"all", "none"};
    for (std::size_t i = 0; i < animation.clips.size(); ++i) choices.push_back(std::to_string(i));
    for (const auto& choice : choices) {
      if (ImGui::Selectable(label(choice).c_str(), choice == current))
        animation.playing = chooseClips(animation.clips, choice);
      remember("animation=" + choice);
    }
    ImGui::EndCombo();
  }
  remember("animation");
  // The timeline spans the longest playing animation; a shorter one repeats within it.
  if (longest <= 0.0) return;
  const auto span = static_cast<float>(longest);
  float at = std::fmod(state.time, span);
  if (at < 0.0f) at += span;
  if (ImGui::SliderFloat("timeline", &at, 0.0f, span, "%.2f s", ImGuiSliderFlags_AlwaysClamp))
    state.time = std::floor(state.time / span) * span + at;
  remember("timeline");
}

void Panel::filesSection(ViewerState& state, const FilesStatus& files) {
  ImGui::TextWrapped("%s", files.source.c_str());
  ImGui::TextDisabled("watching %zu files; drop a .gltf, .glb or .scene.json here to open it",
                      files.watched);
  if (!files.message.empty())
    wrapped(files.error ? kErrorColour : ImVec4(0.6f, 0.9f, 0.6f, 1.0f), files.message);
  if (ImGui::Button("save scene")) state.save = true;
  remember("save");
  showKeys(keys(Action::SaveScene));
  ImGui::SameLine();
  if (ImGui::Button("screenshot")) state.screenshot = true;
  remember("screenshot");
  showKeys(keys(Action::Screenshot));
}

}  // namespace illum::viewer
