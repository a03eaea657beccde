/* Fog (GL 2.1 section 3.10): a lit perspective floor and a row of upright quads receding from
 * the eye, under linear, exp and exp2 fog, each in its own third of the viewport; lines and
 * points in fog; fog state pushed and popped; the fog queries and errors logged. */
#include "common.h"

static void scene(void) {
  int i;
  /* The floor: a strip of quads from z = -1 to z = -12, smooth colours. */
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= 11; ++i) {
    const float z = -1.0f - (float)i;
    glColor3f(0.9f, 0.8f * (float)(i % 2), 0.3f);
    glVertex3f(-1.5f, -1.0f, z);
    glVertex3f(1.5f, -1.0f, z);
  }
  glEnd();
  /* Upright quads at growing depth, flat shaded. */
  glShadeModel(GL_FLAT);
  glBegin(GL_QUADS);
  for (i = 0; i < 4; ++i) {
    const float z = -2.0f - 2.5f * (float)i, x = -1.2f + 0.7f * (float)i;
    glColor3f(0.2f, 0.9f, 0.9f);
    glVertex3f(x, -0.6f, z);
    glVertex3f(x + 0.5f, -0.6f, z);
    glVertex3f(x + 0.5f, 0.2f, z);
    glVertex3f(x, 0.2f, z);
  }
  glEnd();
  glShadeModel(GL_SMOOTH);
  /* A line and points running into the distance. */
  glBegin(GL_LINES);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex3f(-1.0f, 0.6f, -1.5f);
  glVertex3f(1.0f, 0.6f, -12.0f);
  glEnd();
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  /* Placed off pixel boundaries: a size-3 point centred exactly on one rounds either way. */
  for (i = 0; i < 6; ++i) glVertex3f(-0.93f + 0.4f * (float)i, 0.9f, -1.5f - 2.0f * (float)i);
  glEnd();
}

int main(int argc, char** argv) {
  static const GLfloat grey[4] = {0.5f, 0.55f, 0.6f, 1.0f};
  static const GLint int_color[4] = {0x7fffffff, 0, 0x3fffffff, 0x7fffffff};
  GLfloat f[4];
  GLint v;
  begin_program(argc, argv);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);

  glGetIntegerv(GL_FOG_MODE, &v);
  log_int("default mode", v);
  glEnable(GL_FOG);
  glFogfv(GL_FOG_COLOR, grey);

  /* Left third: linear from 2 to 10. */
  glViewport(0, 0, W / 3, H);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 10.0f);
  scene();
  log_error("linear");

  /* Middle third: exp, density 0.25, fog state pushed and changed inside. */
  glPushAttrib(GL_FOG_BIT);
  glViewport(W / 3, 0, W / 3, H);
  glFogi(GL_FOG_MODE, GL_EXP);
  glFogf(GL_FOG_DENSITY, 0.25f);
  scene();
  glPopAttrib();
  glGetIntegerv(GL_FOG_MODE, &v);
  log_int("mode after pop", v);
  log_error("exp");

  /* Right third: exp2, density 0.15, an integer fog colour. */
  glViewport(2 * W / 3, 0, W - 2 * (W / 3), H);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.15f);
  glFogiv(GL_FOG_COLOR, int_color);
  scene();
  log_error("exp2");

  glGetFloatv(GL_FOG_COLOR, f);
  log_int("color r*1000", (GLint)(f[0] * 1000.0f + 0.5f));
  log_int("color b*1000", (GLint)(f[2] * 1000.0f + 0.5f));
  glGetFloatv(GL_FOG_DENSITY, f);
  log_int("density*1000", (GLint)(f[0] * 1000.0f + 0.5f));
  glGetFloatv(GL_FOG_END, f);
  log_int("end", (GLint)f[0]);
  glGetIntegerv(GL_FOG_COORD_SRC, &v);
  log_int("coord src", v);

  glFogf(GL_FOG_DENSITY, -1.0f);
  log_error("negative density");
  glFogi(GL_FOG_MODE, GL_LINE);
  log_error("bad mode");
  glFogf(0x1234, 1.0f);
  log_error("bad pname");
  glBegin(GL_POINTS);
  glFogf(GL_FOG_START, 1.0f);
  glEnd();
  log_error("inside begin");
  glGetBooleanv(GL_FOG, (GLboolean*)f);
  log_int("fog enabled", ((GLboolean*)f)[0]);
  return end_program();
}
