/* The imaging subset's blend colour and equations, glDrawBuffer / glReadBuffer on OSMesa's
 * single buffer (GL_NONE writes depth but no colour), and the transposed matrix loads. */
#include "common.h"

static void rect(float x0, float y0, float x1, float y1, float r, float g, float b, float a) {
  glColor4f(r, g, b, a);
  glRectf(x0, y0, x1, y1);
}

int main(int argc, char** argv) {
  /* A translation by (0.5, 0, 0) and a scale, written row by row. */
  static const GLfloat translate_rows[16] = {0.5f, 0, 0, 0.5f, 0, 0.5f, 0, 0,
                                             0,    0, 1, 0,    0, 0,    0, 1};
  static const GLdouble shift_rows[16] = {1, 0, 0, 0, 0, 1, 0, -0.5, 0, 0, 1, 0, 0, 0, 0, 1};
  GLint v;
  GLfloat f[16]; /* room for a whole matrix */
  GLubyte px[4];
  int i;
  begin_program(argc, argv);
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glGetIntegerv(GL_DRAW_BUFFER, &v);
  log_int("draw buffer", v);
  glGetIntegerv(GL_READ_BUFFER, &v);
  log_int("read buffer", v);
  glGetIntegerv(GL_BLEND_EQUATION, &v);
  log_int("blend equation", v);

  /* A row of five blends of the same source over the background, one per equation. */
  glEnable(GL_BLEND);
  glBlendColor(0.25f, 0.5f, 0.75f, 0.5f);
  {
    const GLenum equations[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN,
                                 GL_MAX};
    for (i = 0; i < 5; ++i) {
      const float x = -1.0f + 0.4f * (float)i;
      glBlendEquation(equations[i]);
      glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA);
      rect(x, 0.6f, x + 0.35f, 0.95f, 0.9f, 0.7f, 0.1f, 0.8f);
      glBlendFunc(GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA);
      rect(x, 0.2f, x + 0.35f, 0.55f, 0.9f, 0.7f, 0.1f, 0.8f);
    }
  }
  glBlendEquation(GL_FUNC_ADD);
  glGetFloatv(GL_BLEND_COLOR, f);
  log_int("blend color g*1000", (GLint)(f[1] * 1000.0f + 0.5f));
  glBlendColor(2.0f, -1.0f, 0.5f, 1.0f);
  glGetFloatv(GL_BLEND_COLOR, f);
  log_int("clamped r*1000", (GLint)(f[0] * 1000.0f + 0.5f));
  log_int("clamped g*1000", (GLint)(f[1] * 1000.0f + 0.5f));
  glBlendEquation(GL_ONE);
  log_error("bad equation");
  glDisable(GL_BLEND);
  log_error("blend");

  /* GL_NONE: the square writes depth only; the square drawn behind it afterwards loses there. */
  glEnable(GL_DEPTH_TEST);
  glDrawBuffer(GL_NONE);
  rect(-0.9f, -0.3f, -0.3f, 0.1f, 1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT); /* nothing: no colour buffer is drawn */
  glDrawBuffer(GL_BACK);
  glTranslatef(0.0f, 0.0f, 0.5f); /* behind the first square (depth greater) */
  rect(-1.0f, -0.2f, -0.5f, 0.0f, 0.0f, 1.0f, 0.0f, 1.0f);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDrawBuffer(GL_FRONT_AND_BACK);
  rect(-0.2f, -0.3f, 0.0f, 0.1f, 1.0f, 1.0f, 1.0f, 1.0f);
  glDrawBuffer(GL_FRONT_RIGHT);
  log_error("front right");
  glDrawBuffer(GL_AUX0);
  log_error("aux0");
  glDrawBuffer(0x1234);
  log_error("bad draw buffer");
  glGetIntegerv(GL_DRAW_BUFFER, &v);
  log_int("draw buffer now", v);

  glReadBuffer(GL_NONE);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_error("read none");
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, f);
  log_error("read depth with none");
  glReadBuffer(GL_BACK);
  glReadPixels(W / 2, H - 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  log_int("read back r", px[0]);
  glReadBuffer(GL_BACK_RIGHT);
  log_error("back right");

  /* Transposed loads: the same triangle moved by a row-major translation-scale, then shifted
   * down by a row-major matrix multiplied on. */
  glMatrixMode(GL_MODELVIEW);
  glLoadTransposeMatrixf(translate_rows);
  glMultTransposeMatrixd(shift_rows);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.5f, 0.0f);
  glVertex2f(-0.5f, -0.9f);
  glColor3f(0.0f, 0.5f, 1.0f);
  glVertex2f(0.5f, -0.9f);
  glColor3f(0.5f, 1.0f, 0.5f);
  glVertex2f(0.0f, 0.2f);
  glEnd();
  glGetFloatv(GL_MODELVIEW_MATRIX, f); /* the first column: 0.5, 0, 0, 0 */
  log_int("m00*1000", (GLint)(f[0] * 1000.0f + 0.5f));
  log_error("transpose");
  return end_program();
}
