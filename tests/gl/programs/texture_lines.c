/* Textured lines and points (GL 2.1 sections 3.4, 3.8.8): a line's level of detail follows
 * the change of its texture coordinates along its major axis, a point samples the base level.
 * Mipmap levels of distinct colours show which level each fragment takes: x- and y-major
 * lines in an orthographic view at several texel scales, lines receding in perspective (the
 * level changes along them), wide lines, and points of sizes 1 and 4. */
#include "common.h"

/* `size` x `size` levels down to 1 x 1, level l a colour of its own from its bits. */
static void level_colors(int size) {
  static GLubyte texels[64 * 64 * 4];
  int l, k;
  for (l = 0; (size >> l) >= 1; ++l) {
    const int s = size >> l;
    for (k = 0; k < s * s; ++k) {
      texels[4 * k + 0] = (GLubyte)(l & 1 ? 255 : 20);
      texels[4 * k + 1] = (GLubyte)(l & 2 ? 255 : 20);
      texels[4 * k + 2] = (GLubyte)(l & 4 ? 255 : 20);
      texels[4 * k + 3] = 255;
    }
    /* Level 0 a ramp, so that magnification shows too. */
    if (l == 0) {
      for (k = 0; k < s * s; ++k) texels[4 * k + 1] = (GLubyte)((k % s) * 4);
    }
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  }
}

int main(int argc, char** argv) {
  static const float scales[6] = {0.5f, 1.5f, 2.5f, 4.0f, 7.0f, 20.0f};
  int i;
  begin_program(argc, argv);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  level_colors(64);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);

  /* x-major lines, s across them, then y-major lines with t changing, at six texel scales. */
  for (i = 0; i < 6; ++i) {
    const float s = scales[i] / 64.0f;
    glBegin(GL_LINES);
    glTexCoord2f(0.0f, 0.1f);
    glVertex2f(2.0f, 3.5f + 4.0f * (float)i);
    glTexCoord2f(s * 60.0f, 0.1f);
    glVertex2f(62.0f, 3.5f + 12.0f * (float)i);
    glTexCoord2f(0.2f, 0.0f);
    glVertex2f(70.5f + 4.0f * (float)i, 2.0f);
    glTexCoord2f(0.2f, s * 56.0f);
    glVertex2f(72.5f + 6.0f * (float)i, 58.0f);
    glEnd();
  }
  /* Wide lines and points. */
  glLineWidth(3.0f);
  glBegin(GL_LINE_STRIP);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(4.0f, 80.0f);
  glTexCoord2f(3.0f, 0.5f);
  glVertex2f(60.0f, 90.0f);
  glTexCoord2f(3.5f, 6.0f);
  glVertex2f(66.0f, 120.0f);
  glEnd();
  glLineWidth(1.0f);
  for (i = 0; i < 6; ++i) {
    glPointSize(i % 2 ? 4.0f : 1.0f);
    glBegin(GL_POINTS);
    glTexCoord2f(0.13f * (float)i, 0.3f);
    glVertex2f(110.5f, 70.5f + 8.0f * (float)i);
    glEnd();
  }
  log_error("orthographic");

  /* Lines receding in perspective in the upper right: the level rises along each. */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glViewport(64, 64, 64, 64);
  glBegin(GL_LINES);
  for (i = 0; i < 9; ++i) {
    const float x = -1.0f + 0.25f * (float)i;
    glTexCoord2f(0.0f, 0.0f);
    glVertex3f(x, -0.6f, -1.2f);
    glTexCoord2f(0.0f, 8.0f);
    glVertex3f(x, -0.6f, -25.0f);
  }
  glEnd();
  log_error("perspective");
  return end_program();
}
