/* glDrawElements from an element array buffer whose indices change between draws:
 * glBufferSubData, glBufferData, writes through glMapBuffer, another offset, another index
 * type over the same bytes, a deleted and re-created buffer; and client-memory indices.
 * softgl keeps the range of a buffer's indices between draws until its data may change
 * (BufferObject::index_scan): a range kept too long would draw the earlier triangles, which
 * Mesa's picture shows it does not. Each draw has its own column of the picture. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define OFFSET(n) ((const GLvoid*)(size_t)(n))

static int g_column;

/* The next column: each draw is moved right by 9 pixels. */
static void next_column(void) {
  glLoadIdentity();
  glTranslatef(9.0f * (GLfloat)g_column++, 0.0f, 0.0f);
}

int main(int argc, char** argv) {
  /* Four triangles of three vertices each, stacked: triangle t spans y 4 + 30 t .. 28 + 30 t. */
  GLfloat positions[12 * 2];
  GLfloat colors[12 * 3];
  const GLuint first[3] = {0, 1, 2}, second[3] = {3, 4, 5};
  const GLuint both[6] = {8, 7, 6, 2, 1, 0}, mapped_in[6] = {9, 10, 11, 3, 4, 5};
  const GLushort shorts[6] = {9, 10, 11, 0, 1, 2};
  const GLuint client_rebased[3] = {5, 4, 3}, client_from_zero[3] = {2, 0, 1};
  GLuint buffer = 0;
  int v;

  for (v = 0; v < 12; ++v) {
    const int t = v / 3, corner = v % 3;
    positions[2 * v] = corner == 1 ? 9.0f : 2.0f;
    positions[2 * v + 1] = 4.0f + 30.0f * (GLfloat)t + (corner == 2 ? 24.0f : 0.0f);
    colors[3 * v] = (GLfloat)((v * 5) % 12) / 11.0f;
    colors[3 * v + 1] = (GLfloat)((v * 7 + 3) % 12) / 11.0f;
    colors[3 * v + 2] = corner == 0 ? 1.0f : 0.25f;
  }

  begin_program(argc, argv);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColorPointer(3, GL_FLOAT, 0, colors);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);

  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof first, first, GL_STATIC_DRAW);
  next_column();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, OFFSET(0));
  next_column();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, OFFSET(0)); /* the same again */
  log_error("first");

  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, sizeof second, second);
  next_column();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, OFFSET(0));
  log_error("sub data");

  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof both, both, GL_DYNAMIC_DRAW);
  next_column();
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, OFFSET(0));
  log_error("new data");

  {
    GLuint* mapped = (GLuint*)glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (mapped != NULL) memcpy(mapped, mapped_in, sizeof mapped_in);
    log_int("unmap", glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER));
  }
  next_column();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, OFFSET(0));
  next_column(); /* more of them */
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, OFFSET(0));
  next_column(); /* the same count at another offset */
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, OFFSET(3 * sizeof(GLuint)));
  log_error("mapped");

  /* The same offset and count, another type: 16-bit indices, then their bytes as 8-bit ones
   * (9, 0, 10 on a little-endian machine: one triangle either way). */
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof shorts, shorts, GL_STATIC_DRAW);
  next_column();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, OFFSET(0));
  next_column();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, OFFSET(0));
  next_column();
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, OFFSET(0));
  log_error("types");

  /* A deleted buffer's name made again is a new, empty object. */
  glDeleteBuffers(1, &buffer);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof second, second, GL_STATIC_DRAW);
  next_column();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, OFFSET(0));
  log_error("made again");

  /* The program's own memory: read at every draw. */
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  next_column();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, client_rebased);
  next_column();
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, client_from_zero);
  glDeleteBuffers(1, &buffer);
  log_error("client");
  return end_program();
}
