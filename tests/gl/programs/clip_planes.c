/* User clip planes (GL 2.1 section 2.12): planes given under one modelview and used under
 * another; triangles, a GL_QUADS quad and a quad strip cut by them (new vertices with
 * interpolated colours), lines and points removed or shortened, two planes at once, more than
 * six planes, glGetClipPlane, and the errors. */
#include <math.h>

#include "common.h"

static void colored_quad(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(x0, y0);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(x1, y0);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(x1, y1);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(x0, y1);
  glEnd();
}

int main(int argc, char** argv) {
  static const GLdouble diagonal[4] = {1.0, 1.0, 0.0, 0.0};  /* x + y >= 0 */
  static const GLdouble right_of[4] = {1.0, 0.0, 0.0, -0.2}; /* x >= 0.2 */
  static const GLdouble below[4] = {0.0, -1.0, 0.0, 0.5};    /* y <= 0.5 */
  GLdouble eq[4];
  GLint v, i;
  begin_program(argc, argv);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glGetIntegerv(GL_MAX_CLIP_PLANES, &v);
  log_int("max planes", v);

  /* Top left: a quad cut by a diagonal plane given under a translation. */
  glPushMatrix();
  glTranslatef(-0.5f, 0.5f, 0.0f);
  glClipPlane(GL_CLIP_PLANE0, diagonal);
  glEnable(GL_CLIP_PLANE0);
  glScalef(0.4f, 0.4f, 1.0f);
  colored_quad(-1.0f, -1.0f, 1.0f, 1.0f);
  glPopMatrix();
  glDisable(GL_CLIP_PLANE0);
  log_error("diagonal");

  /* Top right: two planes at once on a triangle fan, given under a rotation. */
  glPushMatrix();
  glTranslatef(0.5f, 0.5f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glClipPlane(GL_CLIP_PLANE1, right_of);
  glClipPlane(GL_CLIP_PLANE5, below);
  glPopMatrix();
  glEnable(GL_CLIP_PLANE1);
  glEnable(GL_CLIP_PLANE5);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(0.5f, 0.5f);
  for (i = 0; i <= 8; ++i) {
    const float a = (float)i * 0.785398f;
    glColor3f(0.2f + 0.1f * (float)i, 0.3f, 1.0f - 0.1f * (float)i);
    glVertex2f(0.5f + 0.45f * cosf(a), 0.5f + 0.45f * sinf(a));
  }
  glEnd();
  glDisable(GL_CLIP_PLANE1);
  glDisable(GL_CLIP_PLANE5);
  log_error("two planes");

  /* Bottom: a quad strip, lines and points against plane 7 (x >= 0.2 in eye space). */
  glClipPlane((GL_CLIP_PLANE0 + 7), right_of);
  glEnable((GL_CLIP_PLANE0 + 7));
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 4; ++i) {
    const float x = -0.9f + 0.45f * (float)i;
    glColor3f(0.25f * (float)i, 1.0f - 0.25f * (float)i, 0.5f);
    glVertex2f(x, -0.9f);
    glColor3f(1.0f, 0.25f * (float)i, 0.0f);
    glVertex2f(x, -0.5f);
  }
  glEnd();
  glBegin(GL_LINES);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(-0.9f, -0.3f);
  glVertex2f(0.9f, -0.1f);
  glVertex2f(-0.9f, -0.4f);
  glVertex2f(0.1f, -0.4f); /* wholly outside */
  glEnd();
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  for (i = 0; i < 8; ++i) glVertex2f(-0.85f + 0.24f * (float)i, -0.2f);
  glEnd();
  log_error("strip lines points");

  glGetClipPlane(GL_CLIP_PLANE0, eq);
  log_int("plane0 w*1000", (GLint)(eq[3] * 1000.0));
  glGetClipPlane(GL_CLIP_PLANE1, eq);
  log_int("plane1 x*1000", (GLint)(eq[0] * 1000.0 + (eq[0] < 0 ? -0.5 : 0.5)));
  log_int("plane1 y*1000", (GLint)(eq[1] * 1000.0 + (eq[1] < 0 ? -0.5 : 0.5)));
  glGetBooleanv((GL_CLIP_PLANE0 + 7), (GLboolean*)&v);
  log_int("plane7 enabled", ((GLboolean*)&v)[0]);
  glPushAttrib(GL_TRANSFORM_BIT);
  glDisable((GL_CLIP_PLANE0 + 7));
  glPopAttrib();
  log_int("plane7 after pop", glIsEnabled((GL_CLIP_PLANE0 + 7)));

  glClipPlane(GL_CLIP_PLANE0 + 8, diagonal);
  log_error("plane 8");
  glEnable(GL_CLIP_PLANE0 + 8);
  log_error("enable plane 8");
  glGetClipPlane(GL_CLIP_PLANE0 + 8, eq);
  log_error("get plane 8");
  glBegin(GL_POINTS);
  glClipPlane(GL_CLIP_PLANE0, diagonal);
  glEnd();
  log_error("inside begin");
  return end_program();
}
