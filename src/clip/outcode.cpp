// Outcodes: the course text's Cohen-Sutherland region codes (slides 7-8) in homogeneous clip
// space, one bit per plane of the view volume -w <= x, y, z <= w. The computation is the
// textbook's 6-bit form (textbook/outcode_3d.hpp); the pipeline only picks the planes.
#include "clip/clip.hpp"

namespace softgl::clip {

Outcode compute_outcode(const glm::vec4& clip) {
  return textbook::outcode_3d(clip);
}

Outcode compute_outcode(const glm::vec4& clip, const ClipPlanes& planes) {
  return textbook::outcode_3d(clip, planes.guard.x, planes.guard.y);
}

UserOutcode compute_user_outcode(const glm::vec4& clip, const ClipPlanes& planes) {
  UserOutcode code = 0;
  for (int i = 0; i < kMaxUserClipPlanes; ++i) {
    if ((planes.user_enabled >> i & 1) && glm::dot(planes.user[i], clip) < 0.0f) {
      code = static_cast<UserOutcode>(code | 1u << i);
    }
  }
  return code;
}

}  // namespace softgl::clip
