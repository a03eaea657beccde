#pragma once
// The three matrix stacks of GL 2.1 section 2.11.2 and the matrices that glRotate, glScale,
// glTranslate, glFrustum and glOrtho multiply onto the top of the current one.
#include <GL/gl.h>

#include <glm/glm.hpp>
#include <vector>

namespace softgl::gl {

// Stack depths: Mesa's (32 / 32 / 10), at or above GL's minimums of 32 / 2 / 2 (GL 2.1 table
// 6.62), so that a program written against Mesa that pushes its projection matrix more than
// twice runs here too.
inline constexpr int kMaxModelviewDepth = 32;
inline constexpr int kMaxProjectionDepth = 32;
inline constexpr int kMaxTextureDepth = 10;

class MatrixStacks {
 public:
  MatrixStacks();
  // glMatrixMode; false for an unknown mode.
  bool set_mode(GLenum mode);
  GLenum mode() const { return mode_; }
  glm::mat4& top() { return stack(mode_).back(); }
  const glm::mat4& top(GLenum mode) const { return stack(mode).back(); }
  int depth(GLenum mode) const { return static_cast<int>(stack(mode).size()); }
  static int max_depth(GLenum mode);
  // glPushMatrix / glPopMatrix; false on overflow / underflow (the caller reports it).
  bool push();
  bool pop();
  void multiply(const glm::mat4& m) { top() = top() * m; }

 private:
  std::vector<glm::mat4>& stack(GLenum mode);
  const std::vector<glm::mat4>& stack(GLenum mode) const;
  GLenum mode_ = GL_MODELVIEW;
  std::vector<glm::mat4> modelview_, projection_, texture_;
};

// The matrices of section 2.11.2, each exactly as the spec writes it.
glm::mat4 rotation_matrix(float angle_degrees, float x, float y, float z);
glm::mat4 frustum_matrix(double l, double r, double b, double t, double n, double f);
glm::mat4 ortho_matrix(double l, double r, double b, double t, double n, double f);

}  // namespace softgl::gl
