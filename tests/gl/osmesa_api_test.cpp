// softgl-only checks of the C interface, where Mesa cannot be the reference: OSMESA_RGB
// (garbled by Mesa 22's llvmpipe), GL_PHONG_WIN (an extension Mesa lacks), the spec's error
// where Mesa deviates, and calls without a current context.
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

constexpr int kSize = 32;

void draw_scene() {
  glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(-0.9f, -0.9f);
  glColor3f(0.0f, 1.0f, 0.0f);
  glVertex2f(0.9f, -0.6f);
  glColor3f(0.0f, 0.0f, 1.0f);
  glVertex2f(-0.2f, 0.9f);
  glEnd();
  glFinish();
}

// A context on its own buffer, destroyed at the end of the scope.
struct Scoped {
  explicit Scoped(GLenum format, int bytes_per_pixel = 4)
      : context(OSMesaCreateContextExt(format, 24, 0, 0, nullptr)),
        pixels(kSize * kSize * bytes_per_pixel, 0) {
    EXPECT_NE(context, nullptr);
    EXPECT_TRUE(OSMesaMakeCurrent(context, pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  }
  ~Scoped() { OSMesaDestroyContext(context); }
  OSMesaContext context;
  std::vector<GLubyte> pixels;
};

TEST(OsMesaApi, RgbBufferHoldsTheRgbaPictureWithoutAlpha) {
  std::vector<GLubyte> rgba;
  {
    Scoped c(OSMESA_RGBA);
    draw_scene();
    rgba = c.pixels;
  }
  Scoped c(OSMESA_RGB, 3);
  draw_scene();
  for (int i = 0; i < kSize * kSize; ++i)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(c.pixels[3 * i + k], rgba[4 * i + k]) << "pixel " << i;
}

TEST(OsMesaApi, TopDownBufferIsTheFlippedPicture) {
  std::vector<GLubyte> up;
  {
    Scoped c(OSMESA_RGBA);
    draw_scene();
    up = c.pixels;
  }
  Scoped c(OSMESA_RGBA);
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  draw_scene();
  for (int y = 0; y < kSize; ++y)
    ASSERT_EQ(std::memcmp(&c.pixels[4 * kSize * y], &up[4 * kSize * (kSize - 1 - y)], 4 * kSize),
              0);
}

TEST(OsMesaApi, PhongShadingIsAnExtensionAndDraws) {
  Scoped c(OSMESA_RGBA);
  const std::string extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  EXPECT_NE(extensions.find("GL_WIN_phong_shading"), std::string::npos);
  glShadeModel(GL_PHONG_WIN);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  GLint model = 0;
  glGetIntegerv(GL_SHADE_MODEL, &model);
  EXPECT_EQ(model, GL_PHONG_WIN);
  // A lit quad with a tight highlight in its middle: per-fragment lighting finds it there,
  // where per-vertex lighting (all four corners far from it) would not.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat white[4] = {1, 1, 1, 1}, black[4] = {0, 0, 0, 1};
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, black);
  glMaterialfv(GL_FRONT, GL_AMBIENT, black);
  glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
  glBegin(GL_QUADS);
  const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& p : corners) {
    glNormal3f(p[0] * 0.5f, p[1] * 0.5f, 1.0f);
    glVertex2f(p[0], p[1]);
  }
  glEnd();
  GLubyte centre[4], corner[4];
  glReadPixels(kSize / 2, kSize / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
  EXPECT_GT(centre[0], 200);
  EXPECT_LT(corner[0], 20);
}

TEST(OsMesaApi, ReadPixelsWithAnUnknownFormatIsInvalidEnum) {
  Scoped c(OSMESA_RGBA);
  GLubyte pixel[4];
  glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, pixel);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));  // GL 2.1 section 4.3.2; Mesa 22 says OPERATION
}

TEST(OsMesaApi, DrawingFromAMappedBufferIsInvalidOperation) {
  Scoped c(OSMESA_RGBA);
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  const GLfloat points[4] = {0, 0, 0.5f, 0.5f};
  glBufferData(GL_ARRAY_BUFFER, sizeof points, points, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_VERTEX_ARRAY);
  ASSERT_NE(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY), nullptr);
  glDrawArrays(GL_POINTS, 0, 2);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_OPERATION));
  EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
  glDrawArrays(GL_POINTS, 0, 2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glDeleteBuffers(1, &buffer);
}

// glDrawElements finds in its index pass whether the indices are the vertices in order (then
// drawn without a list). Byte indices 250..255, 0..249 are consecutive in 8-bit arithmetic but
// not in order: they must draw as the same indices in 16 bits, not as 0..255.
TEST(OsMesaApi, IndicesThatWrapInTheirTypeAreNotTakenAsInOrder) {
  std::vector<GLfloat> positions;
  std::vector<GLfloat> colors;  // floats: the draw reads the arrays directly
  unsigned seed = 7;
  const auto next = [&] { return (seed = seed * 1103515245u + 12345u) >> 8; };
  for (int i = 0; i < 256; ++i) {
    positions.push_back(static_cast<GLfloat>(next() % 1800) / 1000.0f - 0.9f);
    positions.push_back(static_cast<GLfloat>(next() % 1800) / 1000.0f - 0.9f);
    for (int k = 0; k < 3; ++k) colors.push_back(static_cast<GLfloat>(next() % 256) / 255.0f);
  }
  std::vector<GLubyte> wrapped;
  std::vector<GLushort> wide, in_order;
  for (int i = 0; i < 256; ++i) {
    wrapped.push_back(static_cast<GLubyte>((250 + i) % 256));
    wide.push_back(wrapped.back());
    in_order.push_back(static_cast<GLushort>(i));
  }
  const auto draw = [&](GLenum type, const void* indices) {
    Scoped c(OSMESA_RGBA);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glVertexPointer(2, GL_FLOAT, 0, positions.data());
    glColorPointer(3, GL_FLOAT, 0, colors.data());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawElements(GL_LINE_STRIP, 256, type, indices);
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    return c.pixels;
  };
  const std::vector<GLubyte> bytes = draw(GL_UNSIGNED_BYTE, wrapped.data());
  EXPECT_EQ(bytes, draw(GL_UNSIGNED_SHORT, wide.data()));
  EXPECT_NE(bytes, draw(GL_UNSIGNED_SHORT, in_order.data())) << "the order must show";
}

TEST(OsMesaApi, CallsWithoutCurrentContextDoNothing) {
  ASSERT_TRUE(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0));
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  glBegin(GL_TRIANGLES);
  glEnable(GL_DEPTH_TEST);
  glEnd();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glGetString(GL_VERSION), nullptr);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
}

TEST(OsMesaApi, UnsupportedRequestsFail) {
  EXPECT_EQ(OSMesaCreateContext(OSMESA_RGB_565, nullptr), nullptr);
  const int core[] = {OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(core, nullptr), nullptr);
  const int gl3[] = {OSMESA_CONTEXT_MAJOR_VERSION, 3, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(gl3, nullptr), nullptr);
  const int ok[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 16, 0};
  OSMesaContext c = OSMesaCreateContextAttribs(ok, nullptr);
  ASSERT_NE(c, nullptr);
  std::vector<GLubyte> buffer(16 * 16 * 4);
  EXPECT_FALSE(OSMesaMakeCurrent(c, buffer.data(), GL_FLOAT, 16, 16));
  EXPECT_FALSE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 0, 16));
  EXPECT_TRUE(OSMesaMakeCurrent(c, buffer.data(), GL_UNSIGNED_BYTE, 16, 16));
  GLint bits = 0;
  glGetIntegerv(GL_DEPTH_BITS, &bits);
  EXPECT_EQ(bits, 24);
  OSMesaDestroyContext(c);
}

TEST(OsMesaApi, ClearsReachTheUsersBufferAtFinishAndAtRebinding) {
  // softgl defers a clear of the whole buffer (as llvmpipe does) until the next draw or
  // flush: glFinish, and binding another buffer, must leave it in the user's memory.
  Scoped c(OSMESA_RGBA);
  glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(c.pixels[0], 0);
  EXPECT_EQ(c.pixels[1], 255);
  EXPECT_EQ(c.pixels[4 * kSize * kSize - 3], 255);
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  std::vector<GLubyte> other(kSize * kSize * 4, 0);
  ASSERT_TRUE(OSMesaMakeCurrent(c.context, other.data(), GL_UNSIGNED_BYTE, kSize, kSize));
  EXPECT_EQ(c.pixels[0], 255) << "the first buffer got its clear when it was unbound";
  EXPECT_EQ(c.pixels[1], 0);
  EXPECT_EQ(other[0], 0) << "the new buffer starts as the user left it";
  ASSERT_TRUE(OSMesaMakeCurrent(c.context, c.pixels.data(), GL_UNSIGNED_BYTE, kSize, kSize));
}

TEST(OsMesaApi, DepthBufferIsReadable) {
  Scoped c(OSMESA_RGBA);
  glClearDepth(0.25);
  glClear(GL_DEPTH_BUFFER_BIT);
  GLint w = 0, h = 0, bytes = 0;
  void* depth = nullptr;
  ASSERT_TRUE(OSMesaGetDepthBuffer(c.context, &w, &h, &bytes, &depth));
  EXPECT_EQ(w, kSize);
  EXPECT_EQ(bytes, 4);
  EXPECT_NEAR(static_cast<const GLuint*>(depth)[5] / 4294967295.0, 0.25, 1e-6);
}

TEST(OsMesaApi, IntegerQueriesMapColoursToTheFullRange) {
  Scoped c(OSMESA_RGBA);
  glClearColor(1.0f, 0.0f, 0.5f, 1.0f);
  GLint v[4];
  glGetIntegerv(GL_COLOR_CLEAR_VALUE, v);
  EXPECT_EQ(v[0], 2147483647);
  EXPECT_EQ(v[1], 0);
  EXPECT_NEAR(v[2], 1073741824, 2);
  GLboolean b[4];
  glGetBooleanv(GL_COLOR_CLEAR_VALUE, b);
  EXPECT_EQ(b[1], GL_FALSE);
  EXPECT_EQ(b[2], GL_TRUE);
}

TEST(OsMesaApi, MatricesReadAsIntegersAreRounded) {
  Scoped c(OSMESA_RGBA);
  glScalef(2.6f, 1.0f, 1.0f);
  GLint m[16];
  glGetIntegerv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[0], 3);  // GL 2.1 section 6.1.2: rounded (Mesa 22 maps it like a colour)
  EXPECT_EQ(m[15], 1);
}

// Mesa's depths, 32 projection and 10 texture: the stack holds exactly that many matrices,
// the next push overflows and leaves the stack as it was.
TEST(OsMesaApi, ProjectionAndTextureStacksAreAsDeepAsMesas) {
  Scoped c(OSMESA_RGBA);
  const struct {
    GLenum mode, depth_query, max_query;
    GLint max;
  } stacks[] = {{GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH, 32},
                {GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH, 10}};
  for (const auto& stack : stacks) {
    glMatrixMode(stack.mode);
    GLint max = 0;
    glGetIntegerv(stack.max_query, &max);
    EXPECT_EQ(max, stack.max);
    for (GLint i = 1; i < stack.max; ++i) glPushMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    glPushMatrix();
    EXPECT_EQ(glGetError(), GLenum(GL_STACK_OVERFLOW));
    GLint depth = 0;
    glGetIntegerv(stack.depth_query, &depth);
    EXPECT_EQ(depth, stack.max);
  }
}

TEST(OsMesaApi, CompileAndExecuteRunsWhileRecording) {
  Scoped c(OSMESA_RGBA);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE_AND_EXECUTE);
  glEnable(GL_CULL_FACE);
  glEndList();
  EXPECT_EQ(glIsEnabled(GL_CULL_FACE), GL_TRUE);
  glDisable(GL_CULL_FACE);
  glNewList(list, GL_COMPILE);
  glEnable(GL_DEPTH_TEST);  // recorded only
  glEndList();
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_FALSE);
  glCallList(list);
  EXPECT_EQ(glIsEnabled(GL_DEPTH_TEST), GL_TRUE);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace

// What the GL call-sequence fuzzer found (fuzz/fuzz_gl.cpp), each now an answer instead of a
// crash, an abort or undefined behaviour.
namespace fuzz_findings {

TEST(OsMesaApi, RowLengthShorterThanTheWidthDrawsOverlappingRows) {
  // Mesa accepts it; softgl draws into its own buffer and copies row by row, later rows over
  // earlier ones, instead of ending the program.
  Scoped c(OSMESA_RGBA);
  OSMesaPixelStore(OSMESA_ROW_LENGTH, kSize / 2);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  // Rows start kSize/2 pixels apart and are kSize long: the last one ends at pixel
  // (kSize - 1) * kSize / 2 + kSize - 1; everything up to there is green, nothing after.
  const int end = (kSize - 1) * kSize / 2 + kSize;
  EXPECT_EQ(c.pixels[1], 255);
  EXPECT_EQ(c.pixels[4 * (end - 1) + 1], 255);
  EXPECT_EQ(c.pixels[4 * end + 1], 0);
}

TEST(OsMesaApi, AllocationsTooLargeAreOutOfMemoryErrors) {
#if defined(__SANITIZE_ADDRESS__)
  // ASan's operator new aborts on an impossible size instead of throwing std::bad_alloc.
  GTEST_SKIP() << "AddressSanitizer does not throw std::bad_alloc";
#endif
  Scoped c(OSMESA_RGBA);
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(1) << 50, nullptr, GL_STATIC_DRAW);
  EXPECT_EQ(glGetError(), GLenum(GL_OUT_OF_MEMORY));
  glBufferData(GL_ARRAY_BUFFER, 0, &buffer, GL_STATIC_DRAW);  // size 0 with data: fine
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(OsMesaApi, HugeListRangesAndOddListNamesAreCheap) {
  Scoped c(OSMESA_RGBA);
  const GLuint list = glGenLists(3);
  glDeleteLists(1, 2147483647);  // two billion names: only the existing lists are visited
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(glIsList(list), GL_FALSE);
  const GLfloat names[3] = {1e30f, -1e30f, std::numeric_limits<float>::quiet_NaN()};
  glCallLists(3, GL_FLOAT, names);  // names no list: nothing happens
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(OsMesaApi, EnumsPassedAsOddFloatsAreInvalidEnums) {
  Scoped c(OSMESA_RGBA);
  for (const float v : {-1.0f, 1e30f, 9728.5f, std::numeric_limits<float>::quiet_NaN()}) {
    glFogf(GL_FOG_MODE, v);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)) << v;
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, v);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)) << v;
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, v);
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM)) << v;
  }
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_VALUE));
}

TEST(OsMesaApi, ReadPixelsNearTheEndOfTheIntRangeReadsNothing) {
  Scoped c(OSMESA_RGBA);
  GLubyte px[16] = {7};
  glReadPixels(2147483646, 2147483646, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(px[0], 7);  // outside the window: left alone
}

TEST(OsMesaApi, HugePointsAndTexturedNaNsDrawWithoutUndefinedBehaviour) {
  Scoped c(OSMESA_RGBA);
  glPointSize(1e30f);
  glBegin(GL_POINTS);
  glVertex2f(0.0f, 0.0f);
  glEnd();
  static const GLubyte texel[4] = {255, 0, 0, 255};
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glEnable(GL_TEXTURE_2D);
  glBegin(GL_TRIANGLES);
  glTexCoord4f(1e30f, std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f);  // q = 0
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(0.0f, 1.0f);
  glEnd();
  glFinish();
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace fuzz_findings
