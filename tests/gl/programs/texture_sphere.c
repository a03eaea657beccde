/* Lit, textured spheres (GL 2.1 sections 2.14, 3.8, 3.13): texturing applies to the lit
 * colour, so a specular highlight is modulated too (no separate specular colour). One 64 x 64
 * viewport per case: MODULATE with trilinear mipmaps, REPEAT and a texture matrix that tiles
 * the texture 3 x 2 times; nearest with CLAMP_TO_EDGE; DECAL of an RGBA texture with
 * varying alpha; BLEND of a luminance texture with an environment colour; REPLACE with
 * LINEAR_MIPMAP_NEAREST; NEAREST_MIPMAP_LINEAR of GL_GENERATE_MIPMAP levels; MIRRORED_REPEAT
 * under a rotated texture matrix; flat shading with MODULATE and a luminance-alpha texture
 * under blending; then NEAREST_MIPMAP_NEAREST, GL_CLAMP with a border colour, ADD, and
 * CLAMP_TO_EDGE under a texture matrix that stretches the texture past its edges; and
 * GL_SEPARATE_SPECULAR_COLOR (section 3.9: the highlight added after texturing, untinted)
 * with MODULATE, REPLACE, flat shading and no texture. */
#define W 256
#define H 256
#include <math.h>

#include "common.h"

/* A unit sphere of quad strips with normals and texture coordinates (s around, t up). */
static void sphere(int slices, int stacks) {
  int i, j, k;
  for (i = 0; i < stacks; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= slices; ++j) {
      const double p = 2.0 * 3.14159265358979 * (double)j / slices;
      for (k = 0; k <= 1; ++k) {
        const double t = 3.14159265358979 * ((double)(i + k) / stacks - 0.5);
        glTexCoord2d((double)j / slices, (double)(i + k) / stacks);
        glNormal3d(cos(t) * cos(p), sin(t), cos(t) * sin(p));
        glVertex3d(cos(t) * cos(p), sin(t), cos(t) * sin(p));
      }
    }
    glEnd();
  }
}

/* size x size texels, checks of `square` texels in two colours with a ramp in green and an
 * alpha ramp in x; `channels` 1, 2, 3 or 4 of them packed. */
static void checker(GLubyte* texels, int size, int square, int channels) {
  int x, y, c;
  for (y = 0; y < size; ++y) {
    for (x = 0; x < size; ++x) {
      const int on = ((x / square) + (y / square)) % 2;
      const GLubyte rgba[4] = {(GLubyte)(on ? 240 : 30), (GLubyte)(x * 255 / (size - 1)),
                               (GLubyte)(on ? 50 : 210), (GLubyte)(64 + x * 191 / (size - 1))};
      /* Luminance takes red; luminance-alpha takes red and alpha. */
      const int source[4][4] = {{0}, {0, 3}, {0, 1, 2}, {0, 1, 2, 3}};
      for (c = 0; c < channels; ++c) {
        texels[channels * (y * size + x) + c] = rgba[source[channels - 1][c]];
      }
    }
  }
}

static void cell(int index) {
  glViewport((index % 4) * 64, (index / 4) * 64, 64, 64);
}

static void parameters(GLenum min_filter, GLenum mag_filter, GLenum wrap) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)min_filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)mag_filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wrap);
}

int main(int argc, char** argv) {
  static GLubyte rgba[64 * 64 * 4], rgb[64 * 64 * 3], la[64 * 64 * 2], lum[64 * 64];
  const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const GLfloat grey[4] = {0.8f, 0.8f, 0.8f, 1.0f};
  const GLfloat dim[4] = {0.15f, 0.15f, 0.15f, 1.0f};
  const GLfloat light_position[4] = {2.0f, 2.5f, 3.0f, 1.0f};
  const GLfloat env_color[4] = {0.2f, 0.9f, 0.3f, 1.0f};
  GLuint textures[4];
  GLint v;
  begin_program(argc, argv);
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 0.0f, -2.6f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, light_position);
  glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
  glEnable(GL_TEXTURE_2D);
  glGenTextures(4, textures);

  /* Texture 0: RGBA checks, mipmaps built by GL_GENERATE_MIPMAP. */
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  checker(rgba, 64, 8, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  parameters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT);
  glMatrixMode(GL_TEXTURE);
  glScalef(3.0f, 2.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  cell(0);
  sphere(32, 16);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  parameters(GL_NEAREST, GL_NEAREST, GL_CLAMP_TO_EDGE);
  cell(1);
  sphere(32, 16);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  parameters(GL_LINEAR, GL_LINEAR, GL_REPEAT);
  cell(2);
  sphere(32, 16);
  log_error("rgba");

  /* Texture 1: luminance, BLEND with the environment colour. */
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  checker(lum, 64, 16, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 64, 64, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
  parameters(GL_LINEAR, GL_LINEAR, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  cell(3);
  sphere(32, 16);
  log_error("luminance blend");

  /* Texture 2: RGB, levels given one by one (each a colour of its own from level 1 on). */
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  checker(rgb, 64, 4, 3);
  for (v = 0; v <= 6; ++v) {
    const int size = 64 >> v;
    if (v > 0) {
      int k;
      for (k = 0; k < size * size; ++k) {
        rgb[3 * k + 0] = (GLubyte)(v & 1 ? 255 : 40);
        rgb[3 * k + 1] = (GLubyte)(v & 2 ? 255 : 40);
        rgb[3 * k + 2] = (GLubyte)(v & 4 ? 255 : 40);
      }
    }
    glTexImage2D(GL_TEXTURE_2D, v, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  }
  parameters(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  cell(4);
  sphere(32, 16);
  parameters(GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  cell(5);
  sphere(24, 12);
  log_error("rgb levels");

  /* Texture 0 again: mirrored repeat under a rotated, scaled texture matrix. */
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  parameters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_MIRRORED_REPEAT);
  glMatrixMode(GL_TEXTURE);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glScalef(2.5f, 2.5f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  cell(6);
  sphere(32, 16);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  log_error("mirrored");

  /* Texture 3: luminance-alpha, flat shading, blended over the clear colour. */
  glBindTexture(GL_TEXTURE_2D, textures[3]);
  checker(la, 64, 8, 2);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 64, 64, 0, GL_LUMINANCE_ALPHA,
               GL_UNSIGNED_BYTE, la);
  parameters(GL_LINEAR, GL_LINEAR, GL_REPEAT);
  glShadeModel(GL_FLAT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  cell(7);
  sphere(20, 10);
  glDisable(GL_BLEND);
  glShadeModel(GL_SMOOTH);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
  log_int("luminance alpha internal format", v);
  log_error("luminance alpha");

  /* Third row. Texture 2 (levels of distinct colours): NEAREST_MIPMAP_NEAREST, MODULATE. */
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  parameters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  cell(8);
  sphere(32, 16);
  /* Texture 0: GL_CLAMP with a border colour, coordinates -0.5 .. 1.5 by the texture matrix. */
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  parameters(GL_LINEAR, GL_LINEAR, GL_CLAMP);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, env_color);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(-0.5f, -0.5f, 0.0f);
  glScalef(2.0f, 2.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  cell(9);
  sphere(32, 16);
  /* The same coordinates, CLAMP_TO_EDGE and trilinear. */
  parameters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_CLAMP_TO_EDGE);
  cell(10);
  sphere(32, 16);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  /* Texture 1 (luminance): ADD, the texel added to the lit colour. */
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  cell(11);
  sphere(32, 16);
  log_error("third row");

  /* Fourth row: the specular term as a secondary colour. */
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
  log_int("color control", v);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  parameters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT);
  cell(12);
  sphere(32, 16);
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  parameters(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  cell(13);
  sphere(32, 16);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glShadeModel(GL_FLAT);
  cell(14);
  sphere(20, 10);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_TEXTURE_2D);
  cell(15);
  sphere(32, 16);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, 0x1234);
  log_error("bad color control");
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
  log_int("color control", v);
  return end_program();
}
