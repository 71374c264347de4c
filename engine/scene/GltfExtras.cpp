#include "scene/GltfExtras.hpp"

#include "util/Errors.hpp"

#include <tiny_gltf.h>
#include <cmath>

namespace illum {

IllumExtras::IllumExtras(const tinygltf::Value& extras, std::string where)
    : where_(std::move(where)) {
  if (extras.IsObject() && extras.Has("illum")) {
    illum_ = &extras.Get("illum");
    if (!illum_->IsObject()) throw Error(where_ + ": extras.illum must be an object");
  }
}

std::optional<double> IllumExtras::number(const char* key) const {
  if (!illum_ || !illum_->Has(key)) return std::nullopt;
  const auto& v = illum_->Get(key);
  if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble()))
    throw Error(where_ + ": extras.illum." + key + " must be a finite number");
  return v.GetNumberAsDouble();
}

std::optional<glm::vec3> IllumExtras::color(const char* key) const {
  if (!illum_ || !illum_->Has(key)) return std::nullopt;
  const auto& v = illum_->Get(key);
  bool ok = v.IsArray() && v.ArrayLen() == 3;
  glm::vec3 c(0.0f);
  for (int i = 0; ok && i < 3; ++i) {
    ok = v.Get(i).IsNumber() && std::isfinite(v.Get(i).GetNumberAsDouble()) &&
         v.Get(i).GetNumberAsDouble() >= 0;
    if (ok) c[i] = static_cast<float>(v.Get(i).GetNumberAsDouble());
  }
  if (!ok)
    throw Error(where_ + ": extras.illum." + key + " must be [r, g, b] with finite values >= 0");
  return c;
}

std::optional<std::string> IllumExtras::string(const char* key) const {
  if (!illum_ || !illum_->Has(key)) return std::nullopt;
  const auto& v = illum_->Get(key);
  if (!v.IsString()) throw Error(where_ + ": extras.illum." + key + " must be a string");
  return v.Get<std::string>();
}

std::optional<bool> IllumExtras::boolean(const char* key) const {
  if (!illum_ || !illum_->Has(key)) return std::nullopt;
  const auto& v = illum_->Get(key);
  if (!v.IsBool()) throw Error(where_ + ": extras.illum." + key + " must be true or false");
  return v.Get<bool>();
}

}  // namespace illum
