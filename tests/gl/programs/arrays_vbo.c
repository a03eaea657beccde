/* Vertex arrays of several types, glDrawArrays, glDrawElements, glArrayElement,
 * glInterleavedArrays and GL 1.5 buffer objects with offsets as pointers. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define OFFSET(n) ((const GLvoid*)(size_t)(n))

int main(int argc, char** argv) {
  const GLfloat positions[8] = {4, 70, 40, 70, 40, 120, 4, 120};
  const GLubyte colors[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
  const GLshort short_positions[12] = {50, 70, 0, 90, 72, 0, 60, 124, 0, 46, 110, 0};
  const GLdouble double_colors[12] = {1, 1, 1, 0.2, 0.4, 1, 1, 0.4, 0.2, 0.3, 0.9, 0.3};
  const GLint int_positions[8] = {100, 70, 124, 80, 120, 124, 96, 110};
  const GLuint elements[6] = {0, 1, 2, 0, 2, 3};
  const GLubyte byte_elements[4] = {3, 2, 1, 0};
  /* GL_C4UB_V3F: 4 colour bytes then 3 floats, 16 bytes a vertex. */
  struct {
    GLubyte c[4];
    GLfloat v[3];
  } interleaved[4] = {{{255, 128, 0, 255}, {4, 4, 0}},
                      {{0, 128, 255, 255}, {40, 8, 0}},
                      {{128, 255, 0, 255}, {36, 50, 0}},
                      {{255, 0, 128, 255}, {6, 44, 0}}};
  /* A buffer object holding positions then colours (floats). */
  const GLfloat vbo_data[4 * 2 + 4 * 3] = {50, 4, 90, 10, 86, 50, 54, 46, 1, 0,
                                           0,  0, 1,  0,  0,  0,  1,  1,  1, 1};
  const GLushort vbo_elements[6] = {0, 1, 2, 2, 3, 0};
  GLuint buffers[2];
  GLint value;
  int i;

  begin_program(argc, argv);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);

  /* Float positions, byte colours, glDrawElements with GLuint indices. */
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, elements);
  log_error("float + ubyte");

  /* Float arrays only (the pipeline reads them in place) and elements in an order of their
   * own that covers every vertex once: drawn as listed, a strip of the corners 0, 1, 3, 2
   * that fills the square (in 0, 1, 2, 3 order it would leave a quarter out). */
  {
    const GLuint strip_elements[4] = {0, 1, 3, 2};
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.2f, 0.9f, 0.5f);
    glPushMatrix();
    glTranslatef(100.0f, 8.0f, 0.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    glDrawElements(GL_TRIANGLE_STRIP, 4, GL_UNSIGNED_INT, strip_elements);
    glPopMatrix();
    glEnableClientState(GL_COLOR_ARRAY);
    log_error("permuted elements");
  }

  /* Short positions (size 3), double colours (size 3), glDrawArrays as a polygon. */
  glVertexPointer(3, GL_SHORT, 0, short_positions);
  glColorPointer(3, GL_DOUBLE, 0, double_colors);
  glDrawArrays(GL_POLYGON, 0, 4);
  log_error("short + double");

  /* Int positions with the colour array disabled: the current colour is used. */
  glDisableClientState(GL_COLOR_ARRAY);
  glColor3f(0.8f, 0.3f, 0.8f);
  glVertexPointer(2, GL_INT, 0, int_positions);
  glDrawElements(GL_TRIANGLE_FAN, 4, GL_UNSIGNED_BYTE, byte_elements);
  log_error("int, current colour");

  /* glArrayElement between glBegin and glEnd. */
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, positions);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
  glPushMatrix();
  glTranslatef(60.0f, -6.0f, 0.0f);
  glScalef(0.5f, 0.5f, 1.0f);
  glBegin(GL_QUADS);
  for (i = 0; i < 4; ++i) glArrayElement(i);
  glEnd();
  glPopMatrix();
  log_error("array element");

  /* Interleaved arrays. */
  glInterleavedArrays(GL_C4UB_V3F, 0, interleaved);
  glDrawArrays(GL_QUADS, 0, 4);
  glGetIntegerv(GL_COLOR_ARRAY_SIZE, &value);
  log_int("interleaved colour size", value);
  glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, &value);
  log_int("interleaved stride", value);
  log_error("interleaved");

  /* Buffer objects: positions and colours at offsets, indices from an element buffer. */
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof vbo_data, NULL, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof vbo_data, vbo_data);
  glVertexPointer(2, GL_FLOAT, 0, OFFSET(0));
  glColorPointer(3, GL_FLOAT, 0, OFFSET(8 * sizeof(GLfloat)));
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof vbo_elements, vbo_elements, GL_STATIC_DRAW);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, OFFSET(0));
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &value);
  log_int("array buffer bound", value == (GLint)buffers[0]);
  log_int("is buffer", glIsBuffer(buffers[0]));
  log_error("buffer objects");

  /* The buffer is read when drawing: change it and draw again, moved. */
  {
    const GLfloat moved[8] = {96, 4, 124, 4, 124, 40, 96, 40};
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof moved, moved);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, OFFSET(0));
  }
  {
    GLfloat* mapped = (GLfloat*)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    for (i = 0; i < 8; i += 2) mapped[i] -= 40.0f; /* moved left, drawn once unmapped */
    /* No draw while mapped: GL 2.1 makes it GL_INVALID_OPERATION, Mesa 22's llvmpipe allows
     * it (docs/GL.md); test_gl's OsMesaApi tests check softgl's error. */
    log_int("unmap", glUnmapBuffer(GL_ARRAY_BUFFER));
    glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_SHORT, OFFSET(0));
    log_error("range elements");
    glDrawRangeElements(GL_TRIANGLES, 3, 0, 6, GL_UNSIGNED_SHORT, OFFSET(0));
    log_error("range end before start");
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, buffers);
  log_int("deleted is buffer", glIsBuffer(buffers[0]));
  log_error("buffer update");

  glVertexPointer(5, GL_FLOAT, 0, positions);
  log_error("bad size");
  glVertexPointer(2, GL_UNSIGNED_BYTE, 0, positions);
  log_error("bad type");
  glDrawArrays(GL_TRIANGLES, 0, -1);
  log_error("negative count");
  glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, elements);
  log_error("bad index type");
  glBindBuffer(GL_TEXTURE_2D, 1);
  log_error("bad target");
  glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STATIC_DRAW);
  log_error("no buffer bound");
  return end_program();
}
