#pragma once

namespace illum {

struct Scene;

// Poses Scene::hierarchy at `seconds`: the playing clips' channels (each repeating over its
// duration), the nodes' world transforms, and what their attachments, skins and morph weights make
// of them, with each posed instance's bounds.
void poseHierarchy(Scene& scene, double seconds);

}  // namespace illum
