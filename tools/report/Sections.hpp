#pragma once
#include "Gallery.hpp"

#include <filesystem>

namespace illum::report {

// One function per exercise of the course (shared/seed/TP3-illumination-locale.txt); each renders
// its images into the gallery and writes its section, with numbers measured in this run.
void gouraudTermByTerm(Gallery& g);
void phongAgainstGouraud(Gallery& g, const std::filesystem::path& model);
void blinnPhongAgainstPhong(Gallery& g);
void pbrAgainstPhong(Gallery& g);
void toonShading(Gallery& g, const std::filesystem::path& model);
void lightTypes(Gallery& g);
void manyLightsAndSun(Gallery& g, const std::filesystem::path& sunScene);
void normalMatrix(Gallery& g);

// Shared set-ups.
Material plastic(float shininess);
Scene sphere(int rings, const Material& material);  // one point light above, right and in front
Light pointLight(glm::vec3 position, float intensity, glm::vec3 color = glm::vec3(1.0f));
RenderSettings frame(RenderPath path, View view = View::Final);  // 256x256

}  // namespace illum::report
