/* A GL_QUADS quad cut by the far plane. A quad's two triangles depend on the diagonal: Mesa
 * splits along v0-v2 when the whole draw is inside the view volume and along v1-v3 when any
 * vertex of it needs clipping (docs/GL.md "Quads"); with Gouraud colours the two splits differ by
 * up to 60/255, so this picture fails if softgl picks the other diagonal. */
#include "common.h"

int main(int argc, char** argv) {
  begin_program(argc, argv);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex3f(-4.0f, -1.0f, -5.0f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex3f(4.0f, -1.0f, -5.0f);
  glColor3f(1.0f, 0.0f, 1.0f);
  glVertex3f(4.0f, 3.0f, -20.0f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex3f(-4.0f, 3.0f, -20.0f);
  glEnd();
  log_error("clipped quad");
  return end_program();
}
