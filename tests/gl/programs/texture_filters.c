/* Texture filtering on a perspective floor (GL 2.1 sections 3.8.8-3.8.9), one 64 x 64 viewport
 * per case: nearest and linear; the four mipmap filters on a texture whose levels have
 * distinct colours (so the level of detail each pixel picks shows); GL_CLAMP with a border
 * colour, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT; mipmaps built by GL_GENERATE_MIPMAP. */
#define W 256
#define H 128
#include "common.h"

/* A 32 x 32 checkerboard of 4 x 4 squares with a colour ramp. */
static void checker(GLubyte* texels, int size, int square) {
  int x, y;
  for (y = 0; y < size; ++y) {
    for (x = 0; x < size; ++x) {
      GLubyte* t = texels + 4 * (y * size + x);
      const int on = ((x / square) + (y / square)) % 2;
      t[0] = (GLubyte)(on ? 230 : 40);
      t[1] = (GLubyte)(x * 255 / (size - 1));
      t[2] = (GLubyte)(on ? 60 : 200);
      t[3] = 255;
    }
  }
}

/* A floor from z = -1 to z = -12 with texture coordinates 0..repeat. */
static void floor_quad(float low, float high) {
  glBegin(GL_QUADS);
  glTexCoord2f(low, low);
  glVertex3f(-1.2f, -0.5f, -1.0f);
  glTexCoord2f(high, low);
  glVertex3f(1.2f, -0.5f, -1.0f);
  glTexCoord2f(high, high);
  glVertex3f(1.2f, -0.5f, -12.0f);
  glTexCoord2f(low, high);
  glVertex3f(-1.2f, -0.5f, -12.0f);
  glEnd();
}

static void cell(int index) {
  glViewport((index % 4) * 64, (index / 4) * 64, 64, 64);
}

int main(int argc, char** argv) {
  static GLubyte base[32 * 32 * 4];
  static GLubyte level[32 * 32 * 4];
  static const GLubyte level_colors[6][3] = {{255, 255, 255}, {255, 0, 0},   {0, 255, 0},
                                             {0, 0, 255},     {255, 255, 0}, {255, 0, 255}};
  static const GLenum mip_filters[4] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                        GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
  static const GLfloat border[4] = {0.9f, 0.2f, 0.8f, 1.0f};
  GLuint textures[3];
  GLint v;
  int i, l, k;
  begin_program(argc, argv);
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glGenTextures(3, textures);

  /* Texture 0: the checkerboard, no mipmaps. */
  checker(base, 32, 4);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  cell(0);
  floor_quad(0.0f, 4.0f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  cell(1);
  floor_quad(0.0f, 4.0f);
  log_error("nearest linear");

  /* Texture 1: six levels of one colour each (32 x 32 ... 1 x 1), level 0 the checkerboard. */
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  for (l = 0; l < 6; ++l) {
    const int size = 32 >> l;
    for (k = 0; k < size * size; ++k) {
      level[4 * k + 0] = level_colors[l][0];
      level[4 * k + 1] = level_colors[l][1];
      level[4 * k + 2] = level_colors[l][2];
      level[4 * k + 3] = 255;
    }
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 l == 0 ? base : level);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (i = 0; i < 4; ++i) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)mip_filters[i]);
    cell(2 + i);
    floor_quad(0.0f, 4.0f);
  }
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH, &v);
  log_int("level 3 width", v);
  log_error("mipmap filters");

  /* Texture 0 again: GL_CLAMP with a border colour, coordinates -0.5 .. 1.5. */
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  cell(6);
  floor_quad(-0.5f, 1.5f);
  log_error("clamp");

  /* Texture 2: built by GL_GENERATE_MIPMAP, mirrored repeat, trilinear. */
  glBindTexture(GL_TEXTURE_2D, textures[2]);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  checker(base, 32, 8);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, base);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
  cell(7);
  floor_quad(0.0f, 3.0f);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 5, GL_TEXTURE_WIDTH, &v);
  log_int("generated level 5 width", v);
  log_error("generated");
  return end_program();
}
