/* The whole-frame benchmark of docs/PERFORMANCE.md: one GL 1.x program, built against Mesa's
 * libOSMesa and against libsoftgl_osmesa from this same source. It loads a bench mesh
 * (bench/bench_mesh.hpp) into buffer objects, draws it lit by one positional light with depth
 * test and back-face culling, and prints the median time of a frame (glClear, one
 * glDrawElements, glFinish) over FRAMES frames after two warm-up frames. The last frame is
 * written as a SOFTGLIMG picture (tests/gl/programs/common.h) for comparison.
 *
 * Shading: flat, gouraud, or phong: per-pixel lighting through GL_WIN_phong_shading where the
 * GL offers it (softgl), otherwise through a GLSL program that evaluates the same
 * fixed-function equation per fragment (Mesa).
 *
 * Usage: frame_bench MESH flat|gouraud|phong WIDTH HEIGHT FRAMES PICTURE */
#define GL_GLEXT_LEGACY
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA
#endif

static double now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec * 1e3 + (double)t.tv_nsec / 1e6;
}

static int compare_doubles(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return x < y ? -1 : x > y;
}

static void fail(const char* what) {
  fprintf(stderr, "frame_bench: %s\n", what);
  exit(1);
}

typedef struct {
  uint32_t vertex_count, index_count;
  float sphere[4];
  float* positions;
  float* normals;
  uint32_t* indices;
} Mesh;

static Mesh read_mesh(const char* path) {
  Mesh m;
  char magic[8];
  FILE* f = fopen(path, "rb");
  if (f == NULL) fail("cannot open the mesh");
  if (fread(magic, 1, 8, f) != 8 || memcmp(magic, "SGMESH1\n", 8) != 0) fail("not a bench mesh");
  if (fread(&m.vertex_count, 4, 1, f) != 1 || fread(&m.index_count, 4, 1, f) != 1 ||
      fread(m.sphere, 4, 4, f) != 4)
    fail("truncated mesh header");
  m.positions = malloc((size_t)m.vertex_count * 12);
  m.normals = malloc((size_t)m.vertex_count * 12);
  m.indices = malloc((size_t)m.index_count * 4);
  if (m.positions == NULL || m.normals == NULL || m.indices == NULL) fail("out of memory");
  if (fread(m.positions, 12, m.vertex_count, f) != m.vertex_count ||
      fread(m.normals, 12, m.vertex_count, f) != m.vertex_count ||
      fread(m.indices, 4, m.index_count, f) != m.index_count)
    fail("truncated mesh");
  fclose(f);
  return m;
}

/* GLSL for Mesa's per-pixel Phong: GL's lighting equation (GL 2.1 section 2.14.1) for light 0,
 * positional, non-local viewer, with the fixed-function state as uniforms GLSL 1.20 offers. */
static const char* kVertexShader =
    "#version 120\n"
    "varying vec3 eye_normal; varying vec3 eye_position;\n"
    "void main() {\n"
    "  eye_normal = gl_NormalMatrix * gl_Normal;\n"
    "  eye_position = vec3(gl_ModelViewMatrix * gl_Vertex);\n"
    "  gl_Position = ftransform();\n"
    "}\n";
static const char* kFragmentShader =
    "#version 120\n"
    "varying vec3 eye_normal; varying vec3 eye_position;\n"
    "void main() {\n"
    "  vec3 n = normalize(eye_normal);\n"
    "  vec3 to_light = gl_LightSource[0].position.xyz - eye_position;\n"
    "  float d = length(to_light);\n"
    "  vec3 l = to_light / d;\n"
    "  float att = 1.0 / (gl_LightSource[0].constantAttenuation +\n"
    "                     gl_LightSource[0].linearAttenuation * d +\n"
    "                     gl_LightSource[0].quadraticAttenuation * d * d);\n"
    "  float nl = max(dot(n, l), 0.0);\n"
    "  vec3 h = normalize(l + vec3(0.0, 0.0, 1.0));\n"
    "  float nh = max(dot(n, h), 0.0);\n"
    "  float spec = nl > 0.0 ? pow(nh, gl_FrontMaterial.shininess) : 0.0;\n"
    "  vec4 c = gl_FrontMaterial.emission + gl_LightModel.ambient * gl_FrontMaterial.ambient +\n"
    "      att * (gl_LightSource[0].ambient * gl_FrontMaterial.ambient +\n"
    "             nl * gl_LightSource[0].diffuse * gl_FrontMaterial.diffuse +\n"
    "             spec * gl_LightSource[0].specular * gl_FrontMaterial.specular);\n"
    "  gl_FragColor = vec4(c.rgb, gl_FrontMaterial.diffuse.a);\n"
    "}\n";

/* Through void (*)(void), the generic function pointer type, so the cast is well defined. */
static void use_glsl_phong(void) {
  PFNGLCREATESHADERPROC create_shader =
      (PFNGLCREATESHADERPROC)(void (*)(void))OSMesaGetProcAddress("glCreateShader");
  PFNGLSHADERSOURCEPROC shader_source =
      (PFNGLSHADERSOURCEPROC)(void (*)(void))OSMesaGetProcAddress("glShaderSource");
  PFNGLCOMPILESHADERPROC compile_shader =
      (PFNGLCOMPILESHADERPROC)(void (*)(void))OSMesaGetProcAddress("glCompileShader");
  PFNGLCREATEPROGRAMPROC create_program =
      (PFNGLCREATEPROGRAMPROC)(void (*)(void))OSMesaGetProcAddress("glCreateProgram");
  PFNGLATTACHSHADERPROC attach_shader =
      (PFNGLATTACHSHADERPROC)(void (*)(void))OSMesaGetProcAddress("glAttachShader");
  PFNGLLINKPROGRAMPROC link_program =
      (PFNGLLINKPROGRAMPROC)(void (*)(void))OSMesaGetProcAddress("glLinkProgram");
  PFNGLGETPROGRAMIVPROC get_program =
      (PFNGLGETPROGRAMIVPROC)(void (*)(void))OSMesaGetProcAddress("glGetProgramiv");
  PFNGLUSEPROGRAMPROC use_program =
      (PFNGLUSEPROGRAMPROC)(void (*)(void))OSMesaGetProcAddress("glUseProgram");
  GLuint vs, fs, program;
  GLint linked = 0;
  if (create_shader == NULL || use_program == NULL) fail("no GL_WIN_phong_shading and no GLSL");
  vs = create_shader(GL_VERTEX_SHADER);
  fs = create_shader(GL_FRAGMENT_SHADER);
  shader_source(vs, 1, &kVertexShader, NULL);
  shader_source(fs, 1, &kFragmentShader, NULL);
  compile_shader(vs);
  compile_shader(fs);
  program = create_program();
  attach_shader(program, vs);
  attach_shader(program, fs);
  link_program(program);
  get_program(program, GL_LINK_STATUS, &linked);
  if (!linked) fail("the Phong GLSL program does not link");
  use_program(program);
}

int main(int argc, char** argv) {
  OSMesaContext ctx;
  Mesh mesh;
  GLubyte* buffer;
  GLuint buffers[3];
  double* times;
  int width, height, frames, i;
  const char* shading;
  FILE* picture;
  if (argc != 7) fail("usage: frame_bench MESH flat|gouraud|phong WIDTH HEIGHT FRAMES PICTURE");
  mesh = read_mesh(argv[1]);
  shading = argv[2];
  width = atoi(argv[3]);
  height = atoi(argv[4]);
  frames = atoi(argv[5]);
  if (width <= 0 || height <= 0 || frames <= 0) fail("bad size or frame count");
  buffer = malloc((size_t)width * (size_t)height * 4);
  times = malloc(sizeof(double) * (size_t)frames);
  if (buffer == NULL || times == NULL) fail("out of memory");
  ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (ctx == NULL || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, width, height))
    fail("no context");

  {
    /* Camera: 40 degrees vertical, the mesh's bounding sphere filling the frame's height. */
    const double aspect = (double)width / height, t = tan(20.0 * 3.14159265358979 / 180.0);
    const double r = mesh.sphere[3], distance = r / t;
    const double n = distance - r * 1.5 > distance * 0.05 ? distance - r * 1.5 : distance * 0.05;
    glMatrixMode(GL_PROJECTION);
    glFrustum(-n * t * aspect, n * t * aspect, -n * t, n * t, n, distance + r * 1.5);
    glMatrixMode(GL_MODELVIEW);
    {
      /* One positional light above, left of and in front of the eye (eye coordinates). */
      const GLfloat position[4] = {(GLfloat)(-r), (GLfloat)r, (GLfloat)(r * 0.5), 1.0f};
      const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
      const GLfloat dim[4] = {0.1f, 0.1f, 0.1f, 1.0f};
      const GLfloat material[4] = {0.8f, 0.6f, 0.4f, 1.0f};
      const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
      glLightfv(GL_LIGHT0, GL_POSITION, position);
      glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
      glLightfv(GL_LIGHT0, GL_SPECULAR, white);
      glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
      glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, material);
      glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
      glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32.0f);
    }
    glTranslated(0.0, 0.0, -distance);
    glRotated(20.0, 1.0, 0.0, 0.0);
    glRotated(-30.0, 0.0, 1.0, 0.0);
    glTranslated(-mesh.sphere[0], -mesh.sphere[1], -mesh.sphere[2]);
  }
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glClearColor(0.08f, 0.09f, 0.11f, 1.0f);
  if (strcmp(shading, "flat") == 0) {
    glShadeModel(GL_FLAT);
  } else if (strcmp(shading, "gouraud") == 0) {
    glShadeModel(GL_SMOOTH);
  } else if (strcmp(shading, "phong") == 0) {
    const char* extensions = (const char*)glGetString(GL_EXTENSIONS);
    if (extensions != NULL && strstr(extensions, "GL_WIN_phong_shading") != NULL) {
      glShadeModel(GL_PHONG_WIN);
    } else {
      use_glsl_phong();
    }
  } else {
    fail("shading must be flat, gouraud or phong");
  }

  glGenBuffers(3, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)mesh.vertex_count * 12, mesh.positions, GL_STATIC_DRAW);
  glVertexPointer(3, GL_FLOAT, 0, (const void*)0);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)mesh.vertex_count * 12, mesh.normals, GL_STATIC_DRAW);
  glNormalPointer(GL_FLOAT, 0, (const void*)0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)mesh.index_count * 4, mesh.indices,
               GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  if (glGetError() != GL_NO_ERROR) fail("GL error while setting up");

  for (i = -2; i < frames; ++i) {
    const double start = now_ms();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, (GLsizei)mesh.index_count, GL_UNSIGNED_INT, (const void*)0);
    glFinish();
    if (i >= 0) times[i] = now_ms() - start;
  }
  if (glGetError() != GL_NO_ERROR) fail("GL error while drawing");
  qsort(times, (size_t)frames, sizeof(double), compare_doubles);
  /* The median frame, then the fastest: on a shared machine the fastest is the frame least
     disturbed by others (bench/frame_driver.cpp prints both). */
  printf("%.3f %.3f\n", times[frames / 2], times[0]);

  picture = fopen(argv[6], "wb");
  if (picture == NULL) fail("cannot write the picture");
  fprintf(picture, "SOFTGLIMG %d %d\n", width, height);
  fwrite(buffer, 4, (size_t)width * (size_t)height, picture);
  fclose(picture);
  OSMesaDestroyContext(ctx);
  return 0;
}
