/* The texture environment (GL 2.1 section 3.13, tables 3.22-3.23): every mode (MODULATE,
 * REPLACE, DECAL, BLEND, ADD) with textures of every base format (RGBA, RGB, L, LA, A, I),
 * on Gouraud-coloured, half-transparent quads blended over a background, plus the texture
 * matrix, glTexSubImage2D, the unpack state, glPush/PopAttrib(GL_TEXTURE_BIT), texture object
 * life (delete while bound, glIsTexture) and the errors of the texture commands. */
#include "common.h"

static GLubyte image[8 * 8 * 4];

static void fill_image(void) {
  int x, y;
  for (y = 0; y < 8; ++y) {
    for (x = 0; x < 8; ++x) {
      GLubyte* p = image + 4 * (y * 8 + x);
      p[0] = (GLubyte)(x * 36);
      p[1] = (GLubyte)(y * 36);
      p[2] = (GLubyte)((x + y) % 2 ? 220 : 30);
      p[3] = (GLubyte)(40 + (x * y) * 3);
    }
  }
}

static void quad(float x, float y, float size) {
  glBegin(GL_QUADS);
  glColor4f(1.0f, 0.5f, 0.2f, 0.9f);
  glTexCoord2f(0.0f, 0.0f);
  glVertex2f(x, y);
  glColor4f(0.2f, 1.0f, 0.5f, 0.6f);
  glTexCoord2f(1.0f, 0.0f);
  glVertex2f(x + size, y);
  glColor4f(0.3f, 0.4f, 1.0f, 0.8f);
  glTexCoord2f(1.0f, 1.0f);
  glVertex2f(x + size, y + size);
  glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
  glTexCoord2f(0.0f, 1.0f);
  glVertex2f(x, y + size);
  glEnd();
}

int main(int argc, char** argv) {
  static const GLint formats[6] = {GL_RGBA,  GL_RGB,      GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                   GL_ALPHA, GL_INTENSITY};
  static const GLenum modes[5] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
  static const GLfloat env_color[4] = {0.2f, 0.6f, 0.9f, 0.4f};
  static const GLubyte patch[2 * 2 * 3] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  GLuint textures[6], extra;
  GLint v;
  int f, m;
  begin_program(argc, argv);
  glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_TEXTURE_2D);
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
  fill_image();
  glGenTextures(6, textures);
  for (f = 0; f < 6; ++f) {
    glBindTexture(GL_TEXTURE_2D, textures[f]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f % 2 ? GL_LINEAR : GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, formats[f], 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
  }
  /* A 2 x 2 RGB patch into the RGBA texture, from a client image with 1-byte alignment. */
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, textures[0]);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 5, 2, 2, GL_RGB, GL_UNSIGNED_BYTE, patch);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  log_error("setup");

  /* A 6 x 5 grid: formats across, modes up. */
  for (m = 0; m < 5; ++m) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)modes[m]);
    for (f = 0; f < 6; ++f) {
      glBindTexture(GL_TEXTURE_2D, textures[f]);
      quad(-1.0f + (float)f / 3.0f + 0.01f, -1.0f + (float)m * 0.4f + 0.01f, 0.3f);
    }
  }
  log_error("grid");

  /* The texture matrix: the top strip, texture coordinates scaled and rotated. */
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0.5f, 0.0f);
  glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
  glScalef(2.0f, 2.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBindTexture(GL_TEXTURE_2D, textures[1]);
  glPushAttrib(GL_TEXTURE_BIT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glBindTexture(GL_TEXTURE_2D, textures[3]);
  glPopAttrib();
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
  log_int("binding after pop", v == (GLint)textures[1]);
  glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &v);
  log_int("mode after pop", v);
  glDisable(GL_BLEND);
  quad(-1.0f, 0.99f - 0.1f, 0.1f);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  log_error("texture matrix");

  /* Object life and queries. */
  glGenTextures(1, &extra);
  log_int("generated is texture", glIsTexture(extra));
  glBindTexture(GL_TEXTURE_2D, extra);
  log_int("bound is texture", glIsTexture(extra));
  glDeleteTextures(1, &extra);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
  log_int("binding after delete", v);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &v);
  log_int("max size", v);
  glBindTexture(GL_TEXTURE_2D, textures[4]);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &v);
  log_int("alpha size", v);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
  log_int("internal format", v);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &v);
  log_int("mag filter", v);

  /* Errors, in Mesa's words where the spec leaves room. */
  glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
  log_error("1d target");
  glTexImage2D(GL_TEXTURE_2D, 0, 5, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
  log_error("internal format 5");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 2, GL_RGBA, GL_UNSIGNED_BYTE, image);
  log_error("border 2");
  glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
  log_error("level -1");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, 0x1234, GL_UNSIGNED_BYTE, image);
  log_error("bad format");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, 0x1234, image);
  log_error("bad type");
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, image);
  log_error("depth format");
  glTexSubImage2D(GL_TEXTURE_2D, 0, 7, 7, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, image);
  log_error("sub image outside");
  glTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, image);
  log_error("sub image missing level");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  log_error("mipmap mag filter");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR);
  log_error("bad wrap");
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
  log_error("negative base level");
  glTexParameteri(GL_TEXTURE_2D, 0x1234, 1);
  log_error("bad pname");
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 0x1234);
  log_error("bad env mode");
  glTexEnvi(0x1234, GL_TEXTURE_ENV_MODE, GL_ADD);
  log_error("bad env target");
  glBindTexture(GL_TEXTURE_1D, textures[0]);
  log_error("rebind as 1d");
  glBindTexture(0x1234, textures[0]);
  log_error("bad bind target");
  glGenTextures(-1, &extra);
  log_error("negative count");
  glBegin(GL_POINTS);
  glBindTexture(GL_TEXTURE_2D, 0);
  glEnd();
  log_error("inside begin");
  return end_program();
}
