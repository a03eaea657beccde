/* What every differential program shares: an OSMesa context on a W x H RGBA buffer, a log of
 * glGetError codes and integer queries (compared exactly), and the picture written as
 * "SOFTGLIMG <w> <h>\n" followed by w*h RGBA bytes, bottom row first (compared with metrics).
 * Usage of every program: <program> <picture file> <log file>. */
#ifndef SOFTGL_TEST_GL_COMMON_H
#define SOFTGL_TEST_GL_COMMON_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* 128 x 128 unless a program asks for another size before including this file. */
#ifndef W
#define W 128
#endif
#ifndef H
#define H 128
#endif

static OSMesaContext g_ctx;
static GLubyte g_buffer[W * H * 4];
static FILE* g_log;
static const char* g_picture_path;

/* Creates the context and makes it current on g_buffer; exits with 2 on failure. */
static inline void begin_program(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s PICTURE LOG\n", argv[0]);
    exit(2);
  }
  g_picture_path = argv[1];
  g_log = fopen(argv[2], "w");
  g_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (g_log == NULL || g_ctx == NULL ||
      !OSMesaMakeCurrent(g_ctx, g_buffer, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "%s: no context\n", argv[0]);
    exit(2);
  }
}

/* One line per check: the label and the code glGetError returns now. */
static inline void log_error(const char* label) {
  fprintf(g_log, "%s 0x%04x\n", label, (unsigned)glGetError());
}

static inline void log_int(const char* label, GLint value) {
  fprintf(g_log, "%s %d\n", label, value);
}

static inline void write_picture(const GLubyte* rgba, int w, int h) {
  FILE* f = fopen(g_picture_path, "wb");
  if (f == NULL) exit(3);
  fprintf(f, "SOFTGLIMG %d %d\n", w, h);
  fwrite(rgba, 4, (size_t)w * (size_t)h, f);
  fclose(f);
}

/* glFinish, then the context's buffer becomes the picture. */
static inline int end_program(void) {
  glFinish();
  log_error("end");
  write_picture(g_buffer, W, H);
  OSMesaDestroyContext(g_ctx);
  fclose(g_log);
  return 0;
}

#endif
