/* The classic: three interlocking gears, as a GL 1.x demo draws them, on a 320 x 240 buffer.
 * Each gear is compiled once into a display list (GL_COMPILE) from quad strips and quads:
 * flat-shaded faces and teeth, smooth-shaded inner bore; lit by one directional light with
 * GL_NORMALIZE and per-gear materials; drawn over three animation frames (each frame clears,
 * rotates the view and the gears, and calls the lists), and the last frame is the picture. */
#define W 320
#define H 240
#include <math.h>

#include "common.h"

#define PI 3.14159265358979

/* One gear: a ring of `teeth` teeth, bore radius `bore`, pitch radius `pitch`, teeth `height`
 * tall, `thickness` thick along z and centred on z = 0. */
static void build_gear(double bore, double pitch, double thickness, int teeth, double height) {
  const double r_root = pitch - height / 2.0, r_tip = pitch + height / 2.0;
  const double step = 2.0 * PI / teeth, quarter = step / 4.0;
  const double z = thickness / 2.0;
  int i, side;

  glShadeModel(GL_FLAT);
  /* Both faces: a quad strip between bore and root circle, and a quad per tooth. */
  for (side = 0; side < 2; ++side) {
    const double zs = side == 0 ? z : -z;
    glNormal3d(0.0, 0.0, side == 0 ? 1.0 : -1.0);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= teeth; ++i) {
      const double a = i * step;
      if (side == 0) {
        glVertex3d(bore * cos(a), bore * sin(a), zs);
        glVertex3d(r_root * cos(a), r_root * sin(a), zs);
      } else {
        glVertex3d(r_root * cos(a), r_root * sin(a), zs);
        glVertex3d(bore * cos(a), bore * sin(a), zs);
      }
    }
    glEnd();
    glBegin(GL_QUADS);
    for (i = 0; i < teeth; ++i) {
      const double a = i * step;
      const double corners[4][2] = {{r_root, a},
                                    {r_tip, a + quarter},
                                    {r_tip, a + 2.0 * quarter},
                                    {r_root, a + 3.0 * quarter}};
      int k;
      for (k = 0; k < 4; ++k) {
        const int c = side == 0 ? k : 3 - k; /* the back face winds the other way */
        glVertex3d(corners[c][0] * cos(corners[c][1]), corners[c][0] * sin(corners[c][1]), zs);
      }
    }
    glEnd();
  }

  /* The outside of the teeth: one quad strip around the gear, a flat normal per facet. */
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i < teeth; ++i) {
    const double a = i * step;
    const double profile[5][2] = {{r_root, a},
                                  {r_tip, a + quarter},
                                  {r_tip, a + 2.0 * quarter},
                                  {r_root, a + 3.0 * quarter},
                                  {r_root, a + 4.0 * quarter}};
    int k;
    for (k = 0; k < 4; ++k) {
      const double x0 = profile[k][0] * cos(profile[k][1]);
      const double y0 = profile[k][0] * sin(profile[k][1]);
      const double x1 = profile[k + 1][0] * cos(profile[k + 1][1]);
      const double y1 = profile[k + 1][0] * sin(profile[k + 1][1]);
      glNormal3d(y1 - y0, x0 - x1, 0.0); /* outward, perpendicular to the facet */
      glVertex3d(x0, y0, z);
      glVertex3d(x0, y0, -z);
    }
  }
  glVertex3d(r_root, 0.0, z);
  glVertex3d(r_root, 0.0, -z);
  glEnd();

  /* The bore: smooth, normals pointing at the axle. */
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUAD_STRIP);
  for (i = 0; i <= teeth; ++i) {
    const double a = i * step;
    glNormal3d(-cos(a), -sin(a), 0.0);
    glVertex3d(bore * cos(a), bore * sin(a), -z);
    glVertex3d(bore * cos(a), bore * sin(a), z);
  }
  glEnd();
}

static GLuint compile_gear(const GLfloat color[4], double bore, double pitch, double thickness,
                           int teeth, double height) {
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, color);
  build_gear(bore, pitch, thickness, teeth, height);
  glEndList();
  return list;
}

int main(int argc, char** argv) {
  static const GLfloat light_position[4] = {5.0f, 5.0f, 10.0f, 0.0f};
  static const GLfloat red[4] = {0.8f, 0.1f, 0.0f, 1.0f};
  static const GLfloat green[4] = {0.0f, 0.8f, 0.2f, 1.0f};
  static const GLfloat blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};
  static const GLfloat white[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  GLuint gears[3];
  int frame;

  begin_program(argc, argv);
  glViewport(0, 0, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-(double)W / H, (double)W / H, -1.0, 1.0, 5.0, 60.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(0.0, 0.0, -40.0);

  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glEnable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);

  gears[0] = compile_gear(red, 1.0, 4.0, 1.0, 20, 0.7);
  gears[1] = compile_gear(green, 0.5, 2.0, 2.0, 10, 0.7);
  gears[2] = compile_gear(blue, 1.3, 2.0, 0.5, 10, 0.7);
  log_error("lists");

  for (frame = 0; frame < 3; ++frame) {
    const double angle = 7.0 * frame + 3.0;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotated(20.0 + frame, 1.0, 0.0, 0.0);
    glRotated(30.0 - 2.0 * frame, 0.0, 1.0, 0.0);

    glPushMatrix();
    glTranslated(-3.0, -2.0, 0.0);
    glRotated(angle, 0.0, 0.0, 1.0);
    glCallList(gears[0]);
    glPopMatrix();

    glPushMatrix();
    glTranslated(3.1, -2.0, 0.0);
    glRotated(-2.0 * angle - 9.0, 0.0, 0.0, 1.0);
    glCallList(gears[1]);
    glPopMatrix();

    glPushMatrix();
    glTranslated(-3.1, 4.2, 0.0);
    glRotated(-2.0 * angle - 25.0, 0.0, 0.0, 1.0);
    glCallList(gears[2]);
    glPopMatrix();

    glPopMatrix();
    glFlush();
  }
  log_error("frames");
  return end_program();
}
