/* Which diagonal a GL_QUADS quad is split along, in the three cases that differ: a draw wholly
 * inside the view volume (v0-v2), a draw with one quad crossing the left clip plane (every quad
 * of that draw v1-v3, as Mesa does), and a quad strip crossing it (always v0-v2, the strip's
 * own order). Colours are chosen so that the two diagonals give visibly different pictures. */
#include "common.h"

/* One quad of corners (x0,y0)-(x1,y1), corner colours red, green, blue, white in GL order. */
static void quad(float x0, float y0, float x1, float y1) {
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(x0, y0);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(x1, y0);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(x1, y1);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(x0, y1);
}

int main(int argc, char** argv) {
  begin_program(argc, argv);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glShadeModel(GL_SMOOTH);

  /* Inside the view volume: split v0-v2. */
  glBegin(GL_QUADS);
  quad(-0.9f, 0.4f, -0.4f, 0.9f);
  quad(0.1f, 0.4f, 0.6f, 0.9f);
  glEnd();
  log_error("inside");

  glFinish(); /* ends Mesa's batch: the next draw's clipping must not change this one */

  /* One quad of this draw crosses x = -1: both quads are split v1-v3. */
  glBegin(GL_QUADS);
  quad(-1.4f, -0.3f, -0.5f, 0.3f);
  quad(0.0f, -0.3f, 0.6f, 0.3f);
  glEnd();
  log_error("one clipped");

  glFinish();

  /* A quad strip crossing x = -1, two quads: v0-v2 diagonals, clipped or not. */
  glBegin(GL_QUAD_STRIP);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(-1.3f, -0.9f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(-1.3f, -0.4f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(-0.2f, -0.9f);
  glColor3f(1.0f, 1.0f, 1.0f);
  glVertex2f(-0.2f, -0.4f);
  glColor3f(1.0f, 1.0f, 0.0f);
  glVertex2f(0.7f, -0.9f);
  glColor3f(0.0f, 1.0f, 1.0f);
  glVertex2f(0.7f, -0.4f);
  glEnd();
  log_error("strip");
  return end_program();
}
