#pragma once
// The code fuzz_gl runs on each input, shared with the GoogleTest regression test
// tests/gl/fuzz_regression_test.cpp so that an input saved in tests/regressions/fuzz_gl/
// replays what the fuzzer ran (the test switches off the workarounds for known findings, see
// GlRunOptions, so that a fixed finding replays exactly as found).
//
// The bytes are a program: a header byte for the first context, then up to kGlMaxOps
// operations, each an opcode byte (GlOp) followed by its arguments; reading past the end gives
// zeros. The operations call the C entry points of <GL/gl.h> and <GL/osmesa.h> (nothing of
// softgl's C++ interface) with enums from tables of valid ones or any 32-bit value, floats of
// any bit pattern (NaN, infinities, 1e38, denormals), sizes and counts that are negative or
// huge, on two OSMesa contexts that may be made current, released, destroyed and re-created.
//
// The program is always a correct one where C leaves GL no choice: every pointer it hands the
// library points to memory that holds what the call may read or write. Client arrays point into
// an arena of this entry (or are offsets while a buffer object is bound), and before each draw
// the entry asks GL where the enabled arrays are and skips the draw when a client array would
// be read outside the arena (GL cannot check client pointers; a buffer object's range it must).
// glReadPixels gets a buffer large enough for any rectangle and pack state the entry can set,
// glCallLists and glDrawElements arrays of the size they name, OSMesaMakeCurrent buffers of
// the size it is told. Work is bounded: display-list calls are charged what the lists they can
// reach may cost (a list may call itself, 64 levels deep), and draws their vertices, within a
// budget per input.
//
// A crash, a sanitizer report, a leak, a timeout or a glGetError value that is not a GL error
// code is a finding; GlRunResult::problem describes the last kind.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace softgl::fuzz {

// ---------------------------------------------------------------------------------------------
// Limits of one input.

inline constexpr int kGlMaxOps = 200;
inline constexpr int kGlSize = 32;          // the first context's buffer: 32x32
inline constexpr int kGlMaxRowLength = 64;  // OSMESA_ROW_LENGTH values the program sets
inline constexpr std::size_t kGlArenaBytes = 64 * 1024;  // client arrays and buffer data
inline constexpr std::size_t kGlIndexBytes = 4096;       // glDrawElements' client indices
inline constexpr std::size_t kGlMaxCallLists = 256;      // names per glCallLists
inline constexpr int kGlMaxPackValue = 48;           // GL_PACK_ROW_LENGTH / SKIP_ROWS / SKIP_PIXELS
inline constexpr int kGlMaxReadSize = 40;            // glReadPixels width and height
inline constexpr std::size_t kGlMaxPixelGroup = 16;  // 4 components of 4 bytes
inline constexpr std::size_t kGlMaxReadStride =
    static_cast<std::size_t>(std::max(kGlMaxPackValue, kGlMaxReadSize)) * kGlMaxPixelGroup + 8;
// Any rectangle of at most kGlMaxReadSize a side with any pack state the program can set.
inline constexpr std::size_t kGlReadBytes =
    static_cast<std::size_t>(kGlMaxPackValue + kGlMaxReadSize) *
    (kGlMaxReadStride + kGlMaxPixelGroup);
// Roughly microseconds: a GL call 1, a vertex 4, a clear 4; display-list calls what they reach.
inline constexpr double kGlWorkBudget = 40000.0;
inline constexpr int kGlMaxListNesting = 64;  // GL_MAX_LIST_NESTING

// The operations, in opcode order (fuzz/make_corpus.py has the same list).
enum class GlOp : std::uint8_t {
  Begin,
  End,
  Vertex,
  VertexBurst,
  Color,
  Normal,
  TexCoord,
  Rect,
  MatrixMode,
  LoadMatrix,
  PushPopMatrix,
  Transform,
  FrustumOrtho,
  EnableDisable,
  IsEnabled,
  Light,
  LightModel,
  Material,
  ColorMaterial,
  ShadeCullFront,
  PolygonModeOffset,
  LineWidthPointSize,
  ViewportScissor,
  DepthRangeClearValues,
  Clear,
  FragmentFuncs,
  BlendColorEquation,
  ClipPlane,
  Fog,
  DrawReadBuffer,
  Hint,
  ArrayPointer,
  ClientState,
  InterleavedArrays,
  FillArena,
  DrawArrays,
  DrawElements,
  ArrayElement,
  GenDeleteBuffers,
  BindBuffer,
  BufferData,
  BufferSubData,
  MapBuffer,
  BufferQuery,
  NewList,
  EndList,
  CallList,
  CallLists,
  ListMisc,
  PushPopAttrib,
  PushPopClientAttrib,
  ReadPixels,
  PixelStore,
  GetState,
  GetLightMaterial,
  GetMisc,
  GetError,
  FinishFlush,
  MakeCurrent,
  CreateContext,
  DestroyContext,
  OsMesaPixelStore,
  OsMesaQueries,
  Count
};

// ---------------------------------------------------------------------------------------------
// Enum tables: a byte below 0xf0 picks an entry, 0xf0 and above is followed by any 32-bit value.

inline constexpr auto kGlPrimitives = std::to_array<GLenum>(
    {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
     GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_POLYGON + 1, 0xffffu});

inline constexpr auto kGlCaps = std::to_array<GLenum>({GL_DEPTH_TEST,
                                                       GL_CULL_FACE,
                                                       GL_LIGHTING,
                                                       GL_NORMALIZE,
                                                       GL_RESCALE_NORMAL,
                                                       GL_COLOR_MATERIAL,
                                                       GL_BLEND,
                                                       GL_SCISSOR_TEST,
                                                       GL_ALPHA_TEST,
                                                       GL_POLYGON_OFFSET_FILL,
                                                       GL_POLYGON_OFFSET_LINE,
                                                       GL_POLYGON_OFFSET_POINT,
                                                       GL_TEXTURE_2D,
                                                       GL_TEXTURE_1D,
                                                       GL_DITHER,
                                                       GL_LINE_SMOOTH,
                                                       GL_POINT_SMOOTH,
                                                       GL_POLYGON_SMOOTH,
                                                       GL_FOG,
                                                       GL_STENCIL_TEST,
                                                       GL_LIGHT0,
                                                       GL_LIGHT1,
                                                       GL_LIGHT2,
                                                       GL_LIGHT3,
                                                       GL_LIGHT4,
                                                       GL_LIGHT5,
                                                       GL_LIGHT6,
                                                       GL_LIGHT7,
                                                       GL_LIGHT7 + 1,
                                                       GL_CLIP_PLANE0,
                                                       GL_CLIP_PLANE1,
                                                       GL_CLIP_PLANE2,
                                                       GL_CLIP_PLANE3,
                                                       GL_CLIP_PLANE4,
                                                       GL_CLIP_PLANE5,
                                                       GL_CLIP_PLANE5 + 1,
                                                       GL_CLIP_PLANE5 + 2,
                                                       GL_CLIP_PLANE5 + 3,
                                                       GL_VERTEX_ARRAY,
                                                       GL_COLOR_ARRAY,
                                                       GL_TEXTURE_GEN_S,
                                                       GL_AUTO_NORMAL,
                                                       GL_COLOR_LOGIC_OP,
                                                       GL_LINE_STIPPLE,
                                                       GL_LIGHT0 - 1,
                                                       0});

inline constexpr auto kGlLights =
    std::to_array<GLenum>({GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5,
                           GL_LIGHT6, GL_LIGHT7, GL_LIGHT7 + 1, GL_LIGHT0 - 1, 0});

inline constexpr auto kGlLightParams = std::to_array<GLenum>(
    {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
     GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION,
     GL_EMISSION, GL_SHININESS, GL_AMBIENT_AND_DIFFUSE, 0});

inline constexpr auto kGlMaterialParams = std::to_array<GLenum>(
    {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_AMBIENT_AND_DIFFUSE,
     GL_COLOR_INDEXES, GL_POSITION, GL_SPOT_CUTOFF, 0});

inline constexpr auto kGlFaces =
    std::to_array<GLenum>({GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_NONE, GL_LEFT, GL_FRONT_LEFT});

inline constexpr auto kGlLightModelParams =
    std::to_array<GLenum>({GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER,
                           GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL, GL_AMBIENT, 0});

inline constexpr auto kGlFogParams =
    std::to_array<GLenum>({GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_INDEX,
                           GL_FOG_COLOR, GL_FOG_COORD_SRC, GL_FOG, 0});

// Enum values that some parameters take (glFog's mode, the light model's colour control).
inline constexpr auto kGlParamEnums =
    std::to_array<GLenum>({GL_LINEAR, GL_EXP, GL_EXP2, GL_FRAGMENT_DEPTH, GL_FOG_COORD,
                           GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR, GL_NONE, GL_EXP2 + 1});

inline constexpr auto kGlCompareFuncs =
    std::to_array<GLenum>({GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL,
                           GL_GEQUAL, GL_ALWAYS, GL_ALWAYS + 1, 0});

inline constexpr auto kGlBlendFactors = std::to_array<GLenum>(
    {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
     GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR,
     GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA,
     GL_SRC_ALPHA_SATURATE, GL_SRC_ALPHA_SATURATE + 1, GL_FUNC_ADD});

inline constexpr auto kGlBlendEquations = std::to_array<GLenum>(
    {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX, GL_LOGIC_OP, 0});

inline constexpr auto kGlColorBuffers = std::to_array<GLenum>(
    {GL_NONE, GL_FRONT, GL_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT,
     GL_BACK_RIGHT, GL_FRONT_AND_BACK, GL_AUX0, GL_AUX3, GL_AUX3 + 1, GL_DEPTH});

inline constexpr auto kGlPolygonModes = std::to_array<GLenum>({GL_POINT, GL_LINE, GL_FILL, 0});
inline constexpr auto kGlShadeModels = std::to_array<GLenum>({GL_FLAT, GL_SMOOTH, GL_PHONG_WIN, 0});
inline constexpr auto kGlFrontFaces = std::to_array<GLenum>({GL_CW, GL_CCW, 0});
inline constexpr auto kGlMatrixModes =
    std::to_array<GLenum>({GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_COLOR, 0});
inline constexpr auto kGlHintTargets = std::to_array<GLenum>(
    {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
     GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT, 0});
inline constexpr auto kGlHintModes =
    std::to_array<GLenum>({GL_FASTEST, GL_NICEST, GL_DONT_CARE, 0});

inline constexpr auto kGlClientArrays =
    std::to_array<GLenum>({GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                           GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY, GL_FOG_COORDINATE_ARRAY, 0});

inline constexpr auto kGlTypes = std::to_array<GLenum>(
    {GL_FLOAT, GL_SHORT, GL_INT, GL_DOUBLE, GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT,
     GL_UNSIGNED_INT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES, GL_HALF_FLOAT, 0});

inline constexpr auto kGlIndexTypes = std::to_array<GLenum>(
    {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, 0});

inline constexpr auto kGlInterleavedFormats = std::to_array<GLenum>(
    {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F,
     GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F,
     GL_T4F_C4F_N3F_V4F, GL_T4F_C4F_N3F_V4F + 1, 0});

inline constexpr auto kGlBufferTargets =
    std::to_array<GLenum>({GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_PIXEL_PACK_BUFFER, 0});
inline constexpr auto kGlBufferUsages = std::to_array<GLenum>(
    {GL_STATIC_DRAW, GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_READ, GL_STATIC_COPY,
     GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY, 0});
inline constexpr auto kGlBufferAccess =
    std::to_array<GLenum>({GL_READ_WRITE, GL_READ_ONLY, GL_WRITE_ONLY, 0});
inline constexpr auto kGlBufferParams =
    std::to_array<GLenum>({GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED,
                           GL_BUFFER_MAP_POINTER, 0});
inline constexpr auto kGlListModes = std::to_array<GLenum>({GL_COMPILE, GL_COMPILE_AND_EXECUTE, 0});
inline constexpr auto kGlListTypes = std::to_array<GLenum>(
    {GL_UNSIGNED_BYTE, GL_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT,
     GL_2_BYTES, GL_3_BYTES, GL_4_BYTES, GL_DOUBLE});

inline constexpr auto kGlAttribMasks = std::to_array<GLbitfield>(
    {GL_ALL_ATTRIB_BITS, GL_CURRENT_BIT, GL_ENABLE_BIT, GL_LIGHTING_BIT, GL_TRANSFORM_BIT,
     GL_VIEWPORT_BIT, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT, GL_POLYGON_BIT, GL_FOG_BIT,
     GL_LIST_BIT, GL_HINT_BIT | GL_POINT_BIT | GL_LINE_BIT});
inline constexpr auto kGlClientAttribMasks = std::to_array<GLbitfield>(
    {GL_CLIENT_ALL_ATTRIB_BITS, GL_CLIENT_VERTEX_ARRAY_BIT, GL_CLIENT_PIXEL_STORE_BIT, 0});
inline constexpr auto kGlClearMasks = std::to_array<GLbitfield>(
    {GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT,
     GL_STENCIL_BUFFER_BIT, GL_ACCUM_BUFFER_BIT,
     GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT, 0,
     GL_COLOR_BUFFER_BIT | 1u});

inline constexpr auto kGlReadFormats =
    std::to_array<GLenum>({GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA,
                           GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX,
                           GL_COLOR_INDEX, GL_DEPTH_STENCIL, 0});
inline constexpr auto kGlReadTypes =
    std::to_array<GLenum>({GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT,
                           GL_INT, GL_BYTE, GL_BITMAP, GL_UNSIGNED_SHORT_5_6_5, GL_HALF_FLOAT, 0});

inline constexpr auto kGlPixelStoreParams = std::to_array<GLenum>(
    {GL_PACK_ALIGNMENT,     GL_PACK_ROW_LENGTH,  GL_PACK_SKIP_ROWS,          GL_PACK_SKIP_PIXELS,
     GL_PACK_SWAP_BYTES,    GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH,       GL_UNPACK_SKIP_ROWS,
     GL_UNPACK_SKIP_PIXELS, GL_PACK_LSB_FIRST,   GL_UNPACK_LSB_FIRST,        GL_UNPACK_SWAP_BYTES,
     GL_PACK_IMAGE_HEIGHT,  GL_PACK_SKIP_IMAGES, GL_UNPACK_IMAGE_HEIGHT,     GL_UNPACK_SKIP_IMAGES,
     GL_PACK_ALIGNMENT + 1, GL_MAP_COLOR,        GL_PACK_ROW_LENGTH + 0x100, 0});

// glGet*v names: every one the layer answers, some it does not.
inline constexpr auto kGlStateNames = std::to_array<GLenum>({GL_DEPTH_TEST,
                                                             GL_CULL_FACE,
                                                             GL_LIGHTING,
                                                             GL_BLEND,
                                                             GL_FOG,
                                                             GL_LIGHT0,
                                                             GL_LIGHT7,
                                                             GL_CLIP_PLANE0,
                                                             GL_SCISSOR_TEST,
                                                             GL_MATRIX_MODE,
                                                             GL_MODELVIEW_MATRIX,
                                                             GL_PROJECTION_MATRIX,
                                                             GL_TEXTURE_MATRIX,
                                                             GL_MODELVIEW_STACK_DEPTH,
                                                             GL_PROJECTION_STACK_DEPTH,
                                                             GL_TEXTURE_STACK_DEPTH,
                                                             GL_MAX_MODELVIEW_STACK_DEPTH,
                                                             GL_MAX_PROJECTION_STACK_DEPTH,
                                                             GL_MAX_TEXTURE_STACK_DEPTH,
                                                             GL_VIEWPORT,
                                                             GL_MAX_VIEWPORT_DIMS,
                                                             GL_DEPTH_RANGE,
                                                             GL_SCISSOR_BOX,
                                                             GL_CURRENT_COLOR,
                                                             GL_CURRENT_NORMAL,
                                                             GL_CURRENT_TEXTURE_COORDS,
                                                             GL_COLOR_CLEAR_VALUE,
                                                             GL_DEPTH_CLEAR_VALUE,
                                                             GL_DEPTH_FUNC,
                                                             GL_DEPTH_WRITEMASK,
                                                             GL_COLOR_WRITEMASK,
                                                             GL_CULL_FACE_MODE,
                                                             GL_FRONT_FACE,
                                                             GL_SHADE_MODEL,
                                                             GL_LIGHT_MODEL_AMBIENT,
                                                             GL_LIGHT_MODEL_LOCAL_VIEWER,
                                                             GL_LIGHT_MODEL_TWO_SIDE,
                                                             GL_LIGHT_MODEL_COLOR_CONTROL,
                                                             GL_COLOR_MATERIAL_FACE,
                                                             GL_COLOR_MATERIAL_PARAMETER,
                                                             GL_MAX_LIGHTS,
                                                             GL_BLEND_SRC,
                                                             GL_BLEND_DST,
                                                             GL_BLEND_EQUATION,
                                                             GL_BLEND_COLOR,
                                                             GL_ALPHA_TEST_FUNC,
                                                             GL_ALPHA_TEST_REF,
                                                             GL_POLYGON_MODE,
                                                             GL_POLYGON_OFFSET_FACTOR,
                                                             GL_POLYGON_OFFSET_UNITS,
                                                             GL_LINE_WIDTH,
                                                             GL_POINT_SIZE,
                                                             GL_LINE_WIDTH_RANGE,
                                                             GL_POINT_SIZE_RANGE,
                                                             GL_PACK_ALIGNMENT,
                                                             GL_UNPACK_ALIGNMENT,
                                                             GL_PACK_ROW_LENGTH,
                                                             GL_PACK_SKIP_ROWS,
                                                             GL_PACK_SKIP_PIXELS,
                                                             GL_UNPACK_ROW_LENGTH,
                                                             GL_UNPACK_SKIP_ROWS,
                                                             GL_UNPACK_SKIP_PIXELS,
                                                             GL_PACK_SWAP_BYTES,
                                                             GL_PACK_LSB_FIRST,
                                                             GL_UNPACK_SWAP_BYTES,
                                                             GL_PACK_IMAGE_HEIGHT,
                                                             GL_UNPACK_SKIP_IMAGES,
                                                             GL_RED_BITS,
                                                             GL_GREEN_BITS,
                                                             GL_BLUE_BITS,
                                                             GL_ALPHA_BITS,
                                                             GL_DEPTH_BITS,
                                                             GL_STENCIL_BITS,
                                                             GL_ACCUM_RED_BITS,
                                                             GL_ACCUM_GREEN_BITS,
                                                             GL_ACCUM_BLUE_BITS,
                                                             GL_ACCUM_ALPHA_BITS,
                                                             GL_SUBPIXEL_BITS,
                                                             GL_RGBA_MODE,
                                                             GL_DOUBLEBUFFER,
                                                             GL_STEREO,
                                                             GL_AUX_BUFFERS,
                                                             GL_DRAW_BUFFER,
                                                             GL_READ_BUFFER,
                                                             GL_MAX_CLIP_PLANES,
                                                             GL_FOG_MODE,
                                                             GL_FOG_COORD_SRC,
                                                             GL_FOG_DENSITY,
                                                             GL_FOG_START,
                                                             GL_FOG_END,
                                                             GL_FOG_INDEX,
                                                             GL_FOG_COLOR,
                                                             GL_LIST_BASE,
                                                             GL_LIST_INDEX,
                                                             GL_LIST_MODE,
                                                             GL_ATTRIB_STACK_DEPTH,
                                                             GL_CLIENT_ATTRIB_STACK_DEPTH,
                                                             GL_MAX_ATTRIB_STACK_DEPTH,
                                                             GL_MAX_CLIENT_ATTRIB_STACK_DEPTH,
                                                             GL_MAX_LIST_NESTING,
                                                             GL_PERSPECTIVE_CORRECTION_HINT,
                                                             GL_POINT_SMOOTH_HINT,
                                                             GL_LINE_SMOOTH_HINT,
                                                             GL_POLYGON_SMOOTH_HINT,
                                                             GL_FOG_HINT,
                                                             GL_VERTEX_ARRAY,
                                                             GL_NORMAL_ARRAY,
                                                             GL_COLOR_ARRAY,
                                                             GL_TEXTURE_COORD_ARRAY,
                                                             GL_ARRAY_BUFFER_BINDING,
                                                             GL_ELEMENT_ARRAY_BUFFER_BINDING,
                                                             GL_VERTEX_ARRAY_SIZE,
                                                             GL_VERTEX_ARRAY_TYPE,
                                                             GL_VERTEX_ARRAY_STRIDE,
                                                             GL_VERTEX_ARRAY_BUFFER_BINDING,
                                                             GL_NORMAL_ARRAY_TYPE,
                                                             GL_NORMAL_ARRAY_STRIDE,
                                                             GL_NORMAL_ARRAY_BUFFER_BINDING,
                                                             GL_COLOR_ARRAY_SIZE,
                                                             GL_COLOR_ARRAY_TYPE,
                                                             GL_COLOR_ARRAY_STRIDE,
                                                             GL_COLOR_ARRAY_BUFFER_BINDING,
                                                             GL_TEXTURE_COORD_ARRAY_SIZE,
                                                             GL_TEXTURE_COORD_ARRAY_TYPE,
                                                             GL_TEXTURE_COORD_ARRAY_STRIDE,
                                                             GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING,
                                                             GL_TEXTURE_BINDING_2D,
                                                             GL_MAX_TEXTURE_SIZE,
                                                             GL_VERTEX_ARRAY_POINTER,
                                                             GL_EDGE_FLAG,
                                                             GL_INDEX_MODE,
                                                             GL_MAX_EVAL_ORDER,
                                                             GL_CURRENT_RASTER_POSITION,
                                                             GL_NORMALIZE,
                                                             GL_RESCALE_NORMAL,
                                                             GL_COLOR_MATERIAL,
                                                             0});

inline constexpr auto kGlPointerNames =
    std::to_array<GLenum>({GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER,
                           GL_TEXTURE_COORD_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER, 0});
inline constexpr auto kGlStrings = std::to_array<GLenum>(
    {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS, GL_SHADING_LANGUAGE_VERSION, 0});
inline constexpr auto kGlClipPlanes = std::to_array<GLenum>(
    {GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5,
     GL_CLIP_PLANE5 + 1, GL_CLIP_PLANE5 + 2, GL_CLIP_PLANE5 + 3, 0});

inline constexpr auto kOsMesaFormats =
    std::to_array<GLenum>({OSMESA_RGBA, OSMESA_BGRA, OSMESA_RGB, OSMESA_ARGB, OSMESA_BGR,
                           OSMESA_RGB_565, OSMESA_COLOR_INDEX, 0});
inline constexpr auto kOsMesaGetNames =
    std::to_array<GLenum>({OSMESA_WIDTH, OSMESA_HEIGHT, OSMESA_FORMAT, OSMESA_TYPE,
                           OSMESA_ROW_LENGTH, OSMESA_Y_UP, OSMESA_MAX_WIDTH, OSMESA_MAX_HEIGHT, 0});
inline constexpr auto kOsMesaAttribs = std::to_array<GLenum>(
    {OSMESA_FORMAT, OSMESA_DEPTH_BITS, OSMESA_STENCIL_BITS, OSMESA_ACCUM_BITS, OSMESA_PROFILE,
     OSMESA_CONTEXT_MAJOR_VERSION, OSMESA_CONTEXT_MINOR_VERSION, OSMESA_Y_UP, OSMESA_WIDTH});
inline constexpr auto kOsMesaProcNames = std::to_array<const char*>(
    {"glVertex3f", "OSMesaCreateContextExt", "glBindBuffer", "glNoSuchFunction", "",
     "OSMesaGetProcAddress", "glvertex3f", "glBlendEquation"});

inline constexpr auto kGlSpecialFloats =
    std::to_array<float>({0.0f,
                          -0.0f,
                          1.0f,
                          -1.0f,
                          std::numeric_limits<float>::quiet_NaN(),
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(),
                          1e38f,
                          -1e38f,
                          std::numeric_limits<float>::max(),
                          -std::numeric_limits<float>::max(),
                          std::numeric_limits<float>::min(),
                          std::numeric_limits<float>::denorm_min(),
                          0.5f,
                          3e9f,
                          -3e9f,
                          1e20f,
                          90.0f,
                          128.0f,
                          180.0f,
                          2147483648.0f,
                          4294967296.0f});

inline constexpr auto kGlSpecialInts = std::to_array<std::int32_t>(
    {0, 1, -1, std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::min(),
     std::numeric_limits<std::int32_t>::max() - 1, 65535, 65536, 16384, 16385, 32768, -32768,
     1 << 24});

// ---------------------------------------------------------------------------------------------
// The bytes, read front to back (every read sequenced, so that GCC and clang builds agree).

class GlBytes {
 public:
  GlBytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool more() const { return pos_ < size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t u16() {
    const unsigned lo = byte();
    const unsigned hi = byte();
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    const std::uint32_t hi = u16();
    return lo | (hi << 16);
  }
  std::uint64_t u64() {
    const std::uint64_t lo = u32();
    const std::uint64_t hi = u32();
    return lo | (hi << 32);
  }
  float raw_float() {
    const std::uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
  }
  double raw_double() {
    const std::uint64_t bits = u64();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

  // A float: class byte, then its bytes. Mostly small values (coordinates in [-4, 4)), and
  // special values or any bit pattern.
  float real() { return real_of(byte()); }
  // A double: the same classes, and class 7 any 64-bit pattern.
  double real_d() {
    const std::uint8_t c = byte();
    return c % 8 == 7 ? raw_double() : static_cast<double>(real_of(c));
  }
  std::int32_t integer() {
    const std::uint8_t c = byte();
    switch (c % 8) {
      case 0:
      case 1:
      case 2:
        return static_cast<std::int32_t>(byte() % 40) - 4;
      case 3:
        return static_cast<std::int8_t>(byte());
      case 4:
        return static_cast<std::int16_t>(u16());
      case 5:
        return static_cast<std::int32_t>(u32());
      case 6:
        return kGlSpecialInts[byte() % kGlSpecialInts.size()];
      default:
        return byte();
    }
  }
  template <class T, std::size_t N>
  T pick(const std::array<T, N>& table) {
    static_assert(N > 0 && N < 0xf0);
    const std::uint8_t c = byte();
    if (c >= 0xf0) return static_cast<T>(u32());
    return table[c % N];
  }

 private:
  float real_of(std::uint8_t c) {
    switch (c % 8) {
      case 0:
      case 1:
      case 2:
        return static_cast<float>(static_cast<std::int8_t>(byte())) / 32.0f;
      case 3:
        return static_cast<float>(static_cast<std::int8_t>(byte()));
      case 4:
        return kGlSpecialFloats[byte() % kGlSpecialFloats.size()];
      case 5:
        return raw_float();
      case 6:
        return static_cast<float>(byte()) / 255.0f;
      default:
        return static_cast<float>(static_cast<std::int16_t>(u16())) / 16.0f;
    }
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

// ---------------------------------------------------------------------------------------------

struct GlRunOptions {
  std::FILE* trace = nullptr;  // one line per operation and per GL error, or nothing
  bool workarounds = true;     // leave out the calls of known, unfixed findings
};

struct GlRunResult {
  int ops = 0;          // operations run
  int skipped = 0;      // operations left out: the program would be at fault, or over the budget
  std::string problem;  // what the layer got wrong without crashing; empty when nothing
};

namespace gl_detail {

// Calls the index-th of `f` with `a` (the forms of one command: glVertex2s ... glVertex4sv).
template <class T, class... F>
void dispatch(int index, const T* a, F... f) {
  int k = 0;
  ((k++ == index ? f(a) : void()), ...);
}

inline bool is_gl_error_code(GLenum e) {
  switch (e) {
    case GL_NO_ERROR:
    case GL_INVALID_ENUM:
    case GL_INVALID_VALUE:
    case GL_INVALID_OPERATION:
    case GL_STACK_OVERFLOW:
    case GL_STACK_UNDERFLOW:
    case GL_OUT_OF_MEMORY:
      return true;
    default:
      return false;
  }
}

inline std::size_t type_size(GLint type) {
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE:
      return 1;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT:
      return 2;
    case GL_INT:
    case GL_UNSIGNED_INT:
    case GL_FLOAT:
      return 4;
    default:
      return 8;  // GL_DOUBLE, and anything else as if it were the widest
  }
}

// What the program knows of the display lists it compiled into each list name, as an upper
// bound: the work each holds and the lists it may call (GL_COMPILE_AND_EXECUTE, glListBase
// changes and failed calls all only make the bound larger than the truth).
struct ListGraph {
  struct Node {
    double weight = 0.0;
    std::vector<GLuint> calls;  // glCallList(name) compiled into this list
    double any_calls = 0.0;     // names of glCallLists (offset by a base known only at run time)
  };
  GLuint compiling = 0;  // GL_LIST_INDEX as last seen
  std::map<GLuint, Node> nodes;

  // The most a call of `name` (or, with `any`, of the worst list) may cost at nesting 0.
  double cost(GLuint name, bool any) const {
    std::vector<GLuint> names;
    for (const auto& [n, node] : nodes) names.push_back(n);
    const auto index = [&](GLuint n) -> long {
      const auto it = std::lower_bound(names.begin(), names.end(), n);
      return it != names.end() && *it == n ? it - names.begin() : -1;
    };
    // level[k]: cost of running list k at nesting 64 - d; a call at nesting 64 does nothing.
    std::vector<double> level(names.size(), 1.0), next(names.size());
    double worst = 1.0;
    for (int d = 0; d < kGlMaxListNesting; ++d) {
      double next_worst = 1.0;
      std::size_t k = 0;
      for (const auto& [n, node] : nodes) {
        double c = 1.0 + node.weight + node.any_calls * worst;
        for (const GLuint callee : node.calls) {
          const long i = index(callee);
          c += i < 0 ? 1.0 : level[static_cast<std::size_t>(i)];
        }
        next[k++] = std::min(c, 1e30);
        next_worst = std::max(next_worst, std::min(c, 1e30));
      }
      level.swap(next);
      worst = next_worst;
    }
    if (any) return worst;
    const long i = index(name);
    return i < 0 ? 1.0 : level[static_cast<std::size_t>(i)];
  }
};

// Where one client array is, as glGet says.
struct ArrayView {
  GLint enabled = 0, buffer = 0, size = 4, type = GL_FLOAT, stride = 0;
  const void* pointer = nullptr;
};

struct ArraysView {
  bool valid = false;
  std::array<ArrayView, 4> arrays;  // vertex, normal, colour, texture coordinates
  GLint array_buffer = 0, element_buffer = 0;
};

}  // namespace gl_detail

class GlFuzz {
 public:
  GlFuzz(const std::uint8_t* data, std::size_t size, const GlRunOptions& options)
      : in_(data, size),
        trace_(options.trace),
        workarounds_(options.workarounds),
        memory_(memory()),
        arena_(memory_.arena),
        indices_(memory_.indices),
        names_(memory_.names),
        readback_(memory_.readback),
        scratch_(memory_.scratch),
        pixels_(memory_.pixels) {
    // The same start for every input: floats in [-1, 1) in the arena, so that arrays read from
    // it draw something, and zeros everywhere else.
    std::memcpy(arena_.data(), memory_.pattern.data(), arena_.size());
    for (std::vector<std::uint8_t>* v :
         {&indices_, &names_, &readback_, &scratch_, &pixels_[0], &pixels_[1]})
      std::memset(v->data(), 0, v->size());
  }

  GlRunResult run() {
    // Header byte: the first context's format, depth buffer, buffer alignment and Y_UP.
    const std::uint8_t h = in_.byte();
    static constexpr std::array<GLenum, 4> kFormats = {OSMESA_RGBA, OSMESA_RGBA, OSMESA_BGRA,
                                                       OSMESA_RGB};
    ctx_[0] = OSMesaCreateContextExt(kFormats[h & 3], (h & 4) ? 0 : 24, 0, 0, nullptr);
    if (ctx_[0] != nullptr)
      OSMesaMakeCurrent(ctx_[0], pixels_[0].data() + ((h & 8) ? 1 : 0), GL_UNSIGNED_BYTE, kGlSize,
                        kGlSize);
    if (h & 16) OSMesaPixelStore(OSMESA_Y_UP, 0);
    refresh_current();
    while (in_.more() && result_.ops < kGlMaxOps) {
      const auto op = static_cast<GlOp>(in_.byte() % static_cast<unsigned>(GlOp::Count));
      ++result_.ops;
      step(op);
      check_error(op);
    }
    for (OSMesaContext& c : ctx_) {
      OSMesaDestroyContext(c);
      c = nullptr;
    }
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    if (OSMesaGetCurrentContext() != nullptr && result_.problem.empty())
      result_.problem = "a context is still current after every context was destroyed";
    return result_;
  }

 private:
  // --- bookkeeping

  void refresh_current() {
    const OSMesaContext c = OSMesaGetCurrentContext();
    cur_ = -1;
    for (int s = 0; s < 2; ++s)
      if (c != nullptr && c == ctx_[s]) cur_ = s;
    view_.valid = false;
  }

  gl_detail::ListGraph* graph() { return cur_ < 0 ? nullptr : &graphs_[cur_]; }

  // Takes `units` of the budget; false (and nothing taken) when they do not fit. While a list
  // is compiled, the list's weight grows by as much (list calls count as edges instead).
  bool charge(double units, bool into_list = true) {
    if (work_ + units > kGlWorkBudget) return false;
    work_ += units;
    if (gl_detail::ListGraph* g = graph(); into_list && g != nullptr && g->compiling != 0)
      g->nodes[g->compiling].weight += units;
    return true;
  }

  bool skip() {
    ++result_.skipped;
    if (trace_) std::fprintf(trace_, "  (skipped)\n");
    return false;
  }

  // After each operation, outside what the program opened with glBegin (where glGetError is
  // itself an error).
  void check_error(GlOp op) {
    if (op == GlOp::Begin) begun_ = true;
    if (op == GlOp::End || op == GlOp::MakeCurrent || op == GlOp::CreateContext ||
        op == GlOp::DestroyContext)
      begun_ = false;
    if (begun_) return;
    const GLenum e = glGetError();
    if (trace_ && e != GL_NO_ERROR)
      std::fprintf(trace_, "op %d (%d): error 0x%x\n", result_.ops, static_cast<int>(op), e);
    if (!gl_detail::is_gl_error_code(e) && result_.problem.empty()) {
      char text[96];
      std::snprintf(text, sizeof text, "glGetError returned 0x%x after operation %d (opcode %d)", e,
                    result_.ops, static_cast<int>(op));
      result_.problem = text;
    }
  }

  // An integer query; false when GL answered nothing (no context, or inside glBegin/glEnd).
  static bool get_int(GLenum pname, GLint& out) {
    constexpr GLint kSentinel = -0x5a5a5a5;
    GLint v[16];
    v[0] = kSentinel;
    glGetIntegerv(pname, v);
    if (v[0] == kSentinel) return false;
    out = v[0];
    return true;
  }

  void refresh_list_index() {
    gl_detail::ListGraph* g = graph();
    GLint index = 0;
    if (g != nullptr && get_int(GL_LIST_INDEX, index)) g->compiling = static_cast<GLuint>(index);
  }

  // The client arrays as GL reports them, or the last report when GL cannot answer now
  // (inside glBegin/glEnd, where nothing can change them).
  bool arrays_view(gl_detail::ArraysView& out) {
    static constexpr std::array<std::array<GLenum, 6>, 4> kNames = {{
        {GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_SIZE,
         GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE, GL_VERTEX_ARRAY_POINTER},
        {GL_NORMAL_ARRAY, GL_NORMAL_ARRAY_BUFFER_BINDING, 0, GL_NORMAL_ARRAY_TYPE,
         GL_NORMAL_ARRAY_STRIDE, GL_NORMAL_ARRAY_POINTER},
        {GL_COLOR_ARRAY, GL_COLOR_ARRAY_BUFFER_BINDING, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE,
         GL_COLOR_ARRAY_STRIDE, GL_COLOR_ARRAY_POINTER},
        {GL_TEXTURE_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, GL_TEXTURE_COORD_ARRAY_SIZE,
         GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE,
         GL_TEXTURE_COORD_ARRAY_POINTER},
    }};
    gl_detail::ArraysView v;
    bool ok = get_int(GL_ARRAY_BUFFER_BINDING, v.array_buffer) &&
              get_int(GL_ELEMENT_ARRAY_BUFFER_BINDING, v.element_buffer);
    for (std::size_t i = 0; ok && i < 4; ++i) {
      gl_detail::ArrayView& a = v.arrays[i];
      const auto& n = kNames[i];
      ok = get_int(n[0], a.enabled) && get_int(n[1], a.buffer) &&
           (n[2] == 0 ? (a.size = 3, true) : get_int(n[2], a.size)) && get_int(n[3], a.type) &&
           get_int(n[4], a.stride);
      static const int kSentinel = 0;
      void* p = const_cast<int*>(&kSentinel);
      glGetPointerv(n[5], &p);
      ok = ok && p != &kSentinel;
      a.pointer = p;
    }
    if (ok) {
      v.valid = true;
      view_ = v;
    }
    if (!view_.valid) return false;
    out = view_;
    return true;
  }

  // Whether a draw that may read elements 0..max_index of every enabled array reads only
  // memory the program owns. Arrays in buffer objects are GL's to check.
  bool client_reads_ok(std::uint64_t max_index) {
    if (cur_ < 0) return true;  // no current context: nothing may be read
    gl_detail::ArraysView v;
    if (!arrays_view(v)) return false;
    for (const gl_detail::ArrayView& a : v.arrays) {
      if (!a.enabled || a.buffer != 0) continue;
      if (a.size < 1 || a.size > 4 || a.stride < 0) return false;
      const auto p = reinterpret_cast<std::uintptr_t>(a.pointer);
      const auto base = reinterpret_cast<std::uintptr_t>(arena_.data());
      if (p < base || p >= base + arena_.size()) return false;
      const std::uint64_t element =
          static_cast<std::uint64_t>(a.size) * gl_detail::type_size(a.type);
      const std::uint64_t stride = a.stride > 0 ? static_cast<std::uint64_t>(a.stride) : element;
      const std::uint64_t available = base + arena_.size() - p;
      if (element > available || max_index > (available - element) / stride) return false;
    }
    return true;
  }

  bool element_buffer_bound() {
    gl_detail::ArraysView v;
    return cur_ >= 0 && arrays_view(v) && v.element_buffer != 0;
  }
  bool array_buffer_bound() {
    gl_detail::ArraysView v;
    return cur_ >= 0 && arrays_view(v) && v.array_buffer != 0;
  }

  // --- known findings, left out until they are fixed (docs/ROBUSTNESS.md, "What the fuzzers
  // found") unless GlRunOptions::workarounds is false. None is open: the eleven found so far
  // are fixed and replay from tests/regressions/fuzz_gl/. A new one that stops every run goes
  // here as a test of the calls that reach it, guarded by workarounds_, with a comment naming
  // its input, and goes away with the fix (this file's history has examples).

  // --- argument choices

  std::int32_t count() {
    const std::uint8_t c = in_.byte();
    if (c % 8 < 5) return in_.byte() % 64;
    if (c % 8 < 7) return in_.u16() % 1024;
    return in_.integer();
  }
  std::int32_t stride() {
    switch (in_.byte() % 4) {
      case 0:
        return 0;
      case 1:
        return in_.byte() % 64;
      case 2:
        return (in_.byte() % 16) * 4;
      default:
        return in_.integer();
    }
  }
  GLuint buffer_name() {
    const std::uint8_t c = in_.byte();
    switch (c % 8) {
      case 0:
        return 0;
      case 5:
      case 6:
        return generated_.empty() ? 1u : generated_[in_.byte() % generated_.size()];
      case 7:
        return in_.u32();
      default:
        return 1u + in_.byte() % 8;
    }
  }
  GLuint list_name() {
    const std::uint8_t c = in_.byte();
    if (c % 8 == 0) return 0;
    if (c % 8 == 7) return in_.u32();
    return 1u + in_.byte() % 8;
  }
  // A client pointer into the arena, null, or (while a buffer is bound to GL_ARRAY_BUFFER) an
  // offset into the buffer, small or any value.
  const void* array_pointer() {
    const std::uint8_t c = in_.byte();
    if (c % 8 == 7) return nullptr;
    if (c % 2 == 1 && array_buffer_bound()) {
      const std::uint64_t offset = (c & 0x10) ? in_.u64() : in_.byte();
      return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset));
    }
    return arena_.data() + in_.u16() % arena_.size();
  }
  GLsizeiptr buffer_size() {
    const std::uint8_t c = in_.byte();
    switch (c % 8) {
      case 6: {
        static constexpr std::array<GLsizeiptr, 4> kOdd = {0, -1, -4096,
                                                           std::numeric_limits<GLsizeiptr>::min()};
        return kOdd[in_.byte() % kOdd.size()];
      }
      case 4:
      case 5:
      case 7:
        return static_cast<GLsizeiptr>(in_.u16() % (kGlArenaBytes + 1));
      default:
        return in_.byte();
    }
  }
  GLintptr buffer_offset() {
    const std::uint8_t c = in_.byte();
    if (c % 4 < 2) return in_.byte();
    if (c % 4 == 2) return in_.u16();
    return static_cast<GLintptr>(in_.u64());
  }
  // Pack state the program sets stays within what readback_ was sized for.
  static bool is_pack_layout(GLenum pname) {
    return pname == GL_PACK_ROW_LENGTH || pname == GL_PACK_SKIP_ROWS ||
           pname == GL_PACK_SKIP_PIXELS;
  }
  int pack_value() { return static_cast<int>(in_.byte() % (kGlMaxPackValue + 3)) - 2; }
  int row_length_value() { return static_cast<int>(in_.byte() % (kGlMaxRowLength + 3)) - 2; }

  template <class T>
  T value() {
    if constexpr (std::is_same_v<T, GLfloat>)
      return in_.real();
    else if constexpr (std::is_same_v<T, GLdouble>)
      return in_.real_d();
    else if constexpr (std::is_signed_v<T>)
      return static_cast<T>(in_.integer());
    else
      return static_cast<T>(static_cast<std::uint32_t>(in_.integer()));
  }
  template <class T>
  std::array<T, 16> values(int n) {
    std::array<T, 16> a{};
    for (int i = 0; i < n; ++i) a[static_cast<std::size_t>(i)] = value<T>();
    return a;
  }
  // A parameter vector: numbers, or (for glFog's mode and the like) an enum as a number.
  template <class T>
  std::array<T, 16> params() {
    std::array<T, 16> a{};
    if (in_.byte() & 1) {
      a[0] = static_cast<T>(in_.pick(kGlParamEnums));
      return a;
    }
    return values<T>(4);
  }

  // --- the operations

  void step(GlOp op) {
    using namespace gl_detail;
    if (trace_) std::fprintf(trace_, "op %d: opcode %d\n", result_.ops, static_cast<int>(op));
    switch (op) {
      case GlOp::Begin: {
        const GLenum mode = in_.pick(kGlPrimitives);
        if (charge(1)) glBegin(mode);
        return;
      }
      case GlOp::End:
        if (charge(20)) glEnd();
        return;
      case GlOp::Vertex:
        return vertex();
      case GlOp::VertexBurst: {
        const int n = 1 + in_.byte() % 16;
        const bool colors = in_.byte() & 1;
        if (!charge(5.0 * n)) return (void)skip();
        for (int i = 0; i < n; ++i) {
          if (colors) {
            const GLfloat r = in_.real(), g = in_.real(), b = in_.real();
            glColor3f(r, g, b);
          }
          const GLfloat x = in_.real(), y = in_.real(), z = in_.real();
          glVertex3f(x, y, z);
        }
        return;
      }
      case GlOp::Color:
        return color();
      case GlOp::Normal:
        return normal();
      case GlOp::TexCoord:
        return texcoord();
      case GlOp::Rect:
        return rect();
      case GlOp::MatrixMode: {
        const GLenum mode = in_.pick(kGlMatrixModes);
        if (charge(1)) glMatrixMode(mode);
        return;
      }
      case GlOp::LoadMatrix:
        return load_matrix();
      case GlOp::PushPopMatrix: {
        const std::uint8_t b = in_.byte();
        const int n = 1 + (b >> 1) % 40;
        if (!charge(n)) return (void)skip();
        for (int i = 0; i < n; ++i) (b & 1) ? glPushMatrix() : glPopMatrix();
        return;
      }
      case GlOp::Transform: {
        const std::uint8_t b = in_.byte();
        const double a = in_.real_d(), x = in_.real_d(), y = in_.real_d(), z = in_.real_d();
        const auto f = [](double v) { return static_cast<GLfloat>(v); };
        if (!charge(1)) return;
        switch (b % 6) {
          case 0:
            return glTranslatef(f(x), f(y), f(z));
          case 1:
            return glTranslated(x, y, z);
          case 2:
            return glScalef(f(x), f(y), f(z));
          case 3:
            return glScaled(x, y, z);
          case 4:
            return glRotatef(f(a), f(x), f(y), f(z));
          default:
            return glRotated(a, x, y, z);
        }
      }
      case GlOp::FrustumOrtho: {
        const std::uint8_t b = in_.byte();
        const auto v = values<GLdouble>(6);
        if (!charge(1)) return;
        if (b & 1)
          glFrustum(v[0], v[1], v[2], v[3], v[4], v[5]);
        else
          glOrtho(v[0], v[1], v[2], v[3], v[4], v[5]);
        return;
      }
      case GlOp::EnableDisable: {
        const std::uint8_t b = in_.byte();
        const GLenum cap = in_.pick(kGlCaps);
        if (charge(1)) (b & 1) ? glEnable(cap) : glDisable(cap);
        return;
      }
      case GlOp::IsEnabled: {
        const GLenum cap = in_.byte() & 1 ? in_.pick(kGlClientArrays) : in_.pick(kGlCaps);
        if (charge(1)) glIsEnabled(cap);
        return;
      }
      case GlOp::Light: {
        const std::uint8_t b = in_.byte();
        const GLenum light = in_.pick(kGlLights), pname = in_.pick(kGlLightParams);
        if (!charge(1)) return;
        switch (b % 4) {
          case 0:
            return glLightf(light, pname, in_.real());
          case 1:
            return glLighti(light, pname, in_.integer());
          case 2:
            return glLightfv(light, pname, params<GLfloat>().data());
          default:
            return glLightiv(light, pname, params<GLint>().data());
        }
      }
      case GlOp::LightModel: {
        const std::uint8_t b = in_.byte();
        const GLenum pname = in_.pick(kGlLightModelParams);
        if (!charge(1)) return;
        switch (b % 4) {
          case 0:
            return glLightModelf(pname, in_.real());
          case 1:
            return glLightModeli(
                pname, b & 4 ? static_cast<GLint>(in_.pick(kGlParamEnums)) : in_.integer());
          case 2:
            return glLightModelfv(pname, params<GLfloat>().data());
          default:
            return glLightModeliv(pname, params<GLint>().data());
        }
      }
      case GlOp::Material: {
        const std::uint8_t b = in_.byte();
        const GLenum face = in_.pick(kGlFaces), pname = in_.pick(kGlMaterialParams);
        if (!charge(1)) return;
        switch (b % 4) {
          case 0:
            return glMaterialf(face, pname, in_.real());
          case 1:
            return glMateriali(face, pname, in_.integer());
          case 2:
            return glMaterialfv(face, pname, values<GLfloat>(4).data());
          default:
            return glMaterialiv(face, pname, values<GLint>(4).data());
        }
      }
      case GlOp::ColorMaterial: {
        const GLenum face = in_.pick(kGlFaces), mode = in_.pick(kGlMaterialParams);
        if (charge(1)) glColorMaterial(face, mode);
        return;
      }
      case GlOp::ShadeCullFront: {
        const std::uint8_t b = in_.byte();
        if (!charge(1)) return;
        if (b % 3 == 0) return glShadeModel(in_.pick(kGlShadeModels));
        if (b % 3 == 1) return glCullFace(in_.pick(kGlFaces));
        return glFrontFace(in_.pick(kGlFrontFaces));
      }
      case GlOp::PolygonModeOffset: {
        const std::uint8_t b = in_.byte();
        if (!charge(1)) return;
        if (b & 1) {
          const GLenum face = in_.pick(kGlFaces), mode = in_.pick(kGlPolygonModes);
          return glPolygonMode(face, mode);
        }
        const GLfloat factor = in_.real(), units = in_.real();
        return glPolygonOffset(factor, units);
      }
      case GlOp::LineWidthPointSize: {
        const std::uint8_t b = in_.byte();
        const GLfloat v = in_.real();
        if (charge(1)) (b & 1) ? glLineWidth(v) : glPointSize(v);
        return;
      }
      case GlOp::ViewportScissor: {
        const std::uint8_t b = in_.byte();
        const auto v = values<GLint>(4);
        if (charge(1))
          (b & 1) ? glViewport(v[0], v[1], v[2], v[3]) : glScissor(v[0], v[1], v[2], v[3]);
        return;
      }
      case GlOp::DepthRangeClearValues: {
        const std::uint8_t b = in_.byte();
        if (!charge(1)) return;
        if (b % 3 == 0) {
          const double n = in_.real_d(), f = in_.real_d();
          return glDepthRange(n, f);
        }
        if (b % 3 == 1) return glClearDepth(in_.real_d());
        const auto c = values<GLfloat>(4);
        return glClearColor(c[0], c[1], c[2], c[3]);
      }
      case GlOp::Clear: {
        const GLbitfield mask = in_.pick(kGlClearMasks);
        if (charge(4)) glClear(mask);
        return;
      }
      case GlOp::FragmentFuncs: {
        const std::uint8_t b = in_.byte();
        if (!charge(1)) return;
        switch (b % 5) {
          case 0:
            return glDepthFunc(in_.pick(kGlCompareFuncs));
          case 1:
            return glDepthMask(in_.byte());
          case 2: {
            const GLboolean r = in_.byte(), g = in_.byte(), bl = in_.byte(), a = in_.byte();
            return glColorMask(r, g, bl, a);
          }
          case 3: {
            const GLenum func = in_.pick(kGlCompareFuncs);
            return glAlphaFunc(func, in_.real());
          }
          default: {
            const GLenum s = in_.pick(kGlBlendFactors), d = in_.pick(kGlBlendFactors);
            return glBlendFunc(s, d);
          }
        }
      }
      case GlOp::BlendColorEquation: {
        const std::uint8_t b = in_.byte();
        if (!charge(1)) return;
        if (b & 1) {
          const auto c = values<GLfloat>(4);
          return glBlendColor(c[0], c[1], c[2], c[3]);
        }
        return glBlendEquation(in_.pick(kGlBlendEquations));
      }
      case GlOp::ClipPlane: {
        const std::uint8_t b = in_.byte();
        const GLenum plane = in_.pick(kGlClipPlanes);
        const auto eq = values<GLdouble>(4);
        if (!charge(2)) return;
        glClipPlane(plane, eq.data());
        if (b & 1) {
          std::array<GLdouble, 16> out{};
          glGetClipPlane(in_.pick(kGlClipPlanes), out.data());
        }
        return;
      }
      case GlOp::Fog: {
        const std::uint8_t b = in_.byte();
        const GLenum pname = in_.pick(kGlFogParams);
        if (!charge(1)) return;
        switch (b % 4) {
          case 0: {
            const GLfloat v = in_.real();
            return glFogf(pname, v);
          }
          case 1: {
            const GLint v = b & 4 ? static_cast<GLint>(in_.pick(kGlParamEnums)) : in_.integer();
            return glFogi(pname, v);
          }
          case 2: {
            const auto v = params<GLfloat>();
            return glFogfv(pname, v.data());
          }
          default: {
            const auto v = params<GLint>();
            return glFogiv(pname, v.data());
          }
        }
      }
      case GlOp::DrawReadBuffer: {
        const std::uint8_t b = in_.byte();
        const GLenum buffer = in_.pick(kGlColorBuffers);
        if (charge(1)) (b & 1) ? glDrawBuffer(buffer) : glReadBuffer(buffer);
        return;
      }
      case GlOp::Hint: {
        const GLenum target = in_.pick(kGlHintTargets), mode = in_.pick(kGlHintModes);
        if (charge(1)) glHint(target, mode);
        return;
      }
      case GlOp::ArrayPointer: {
        const std::uint8_t b = in_.byte();
        static constexpr std::array<GLint, 8> kSizes = {2, 3, 4, 1, 0, 5, -1, 4};
        const GLint size = in_.pick(kSizes);
        const GLenum type = in_.pick(kGlTypes);
        const GLsizei s = stride();
        const void* p = array_pointer();
        view_.valid = false;
        if (!charge(1)) return;
        switch (b % 4) {
          case 0:
            return glVertexPointer(size, type, s, p);
          case 1:
            return glNormalPointer(type, s, p);
          case 2:
            return glColorPointer(size, type, s, p);
          default:
            return glTexCoordPointer(size, type, s, p);
        }
      }
      case GlOp::ClientState: {
        const std::uint8_t b = in_.byte();
        const GLenum array = in_.pick(kGlClientArrays);
        view_.valid = false;
        if (charge(1)) (b & 1) ? glEnableClientState(array) : glDisableClientState(array);
        return;
      }
      case GlOp::InterleavedArrays: {
        const GLenum format = in_.pick(kGlInterleavedFormats);
        const GLsizei s = stride();
        const void* p = array_pointer();
        view_.valid = false;
        if (charge(1)) glInterleavedArrays(format, s, p);
        return;
      }
      case GlOp::FillArena: {
        // The program writes its arrays: bytes of the input, or small floats or shorts.
        const std::uint8_t b = in_.byte();
        const std::size_t at = in_.u16() % arena_.size();
        const std::size_t n = 1 + in_.byte() % 64;
        for (std::size_t i = 0; i < n; ++i) {
          if (b % 3 == 0) {
            if (at + i < arena_.size()) arena_[at + i] = in_.byte();
          } else if (b % 3 == 1) {
            const float f = in_.real();
            if (at + 4 * i + 4 <= arena_.size()) std::memcpy(&arena_[at + 4 * i], &f, 4);
          } else {
            const auto s = static_cast<std::int16_t>(in_.integer());
            if (at + 2 * i + 2 <= arena_.size()) std::memcpy(&arena_[at + 2 * i], &s, 2);
          }
        }
        return;
      }
      case GlOp::DrawArrays:
        return draw_arrays();
      case GlOp::DrawElements:
        return draw_elements();
      case GlOp::ArrayElement: {
        const GLint i = (in_.byte() & 1) ? in_.byte() % 64 : in_.integer();
        if (!client_reads_ok(i >= 0 ? static_cast<std::uint64_t>(i) : ~std::uint64_t{0}))
          return (void)skip();
        if (charge(4)) glArrayElement(i);
        return;
      }
      case GlOp::GenDeleteBuffers:
        return gen_delete_buffers();
      case GlOp::BindBuffer: {
        const GLenum target = in_.pick(kGlBufferTargets);
        const GLuint name = buffer_name();
        view_.valid = false;
        if (charge(1)) glBindBuffer(target, name);
        return;
      }
      case GlOp::BufferData: {
        const GLenum target = in_.pick(kGlBufferTargets);
        const GLsizeiptr size = buffer_size();
        const bool with_data = in_.byte() & 1;
        const GLenum usage = in_.pick(kGlBufferUsages);
        const void* data = with_data && size >= 0 && static_cast<std::size_t>(size) <= arena_.size()
                               ? arena_.data()
                               : nullptr;
        if (charge(2 + static_cast<double>(std::max<GLsizeiptr>(size, 0)) / 4096.0))
          glBufferData(target, size, data, usage);
        return;
      }
      case GlOp::BufferSubData: {
        const std::uint8_t b = in_.byte();
        const GLenum target = in_.pick(kGlBufferTargets);
        const GLintptr offset = buffer_offset();
        GLsizeiptr size = buffer_size();
        if (size > 0) size = std::min<GLsizeiptr>(size, static_cast<GLsizeiptr>(scratch_.size()));
        if (!charge(2)) return;
        if (b & 1)
          glGetBufferSubData(target, offset, size, scratch_.data());
        else
          glBufferSubData(target, offset, size, arena_.data());
        return;
      }
      case GlOp::MapBuffer: {
        const std::uint8_t b = in_.byte();
        const GLenum target = in_.pick(kGlBufferTargets);
        if (!charge(2)) return;
        if (b & 1) {
          glUnmapBuffer(target);
          return;
        }
        auto* p = static_cast<std::uint8_t*>(glMapBuffer(target, in_.pick(kGlBufferAccess)));
        GLint size = -1;
        glGetBufferParameteriv(target, GL_BUFFER_SIZE, &size);
        if (p != nullptr && size > 0) {
          // The mapping holds the buffer's bytes: the program reads and writes them.
          const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(size), 64);
          unsigned sum = 0;
          for (std::size_t i = 0; i < n; ++i) sum += p[static_cast<std::size_t>(size) - 1 - i];
          for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(in_.byte() + sum);
        }
        if (b & 2) glUnmapBuffer(target);
        return;
      }
      case GlOp::BufferQuery: {
        const std::uint8_t b = in_.byte();
        const GLenum target = in_.pick(kGlBufferTargets), pname = in_.pick(kGlBufferParams);
        if (!charge(1)) return;
        std::array<GLint, 16> out{};
        glGetBufferParameteriv(target, pname, out.data());
        if (b & 1) glIsBuffer(buffer_name());
        return;
      }
      case GlOp::NewList: {
        const GLuint name = list_name();
        const GLenum mode = in_.pick(kGlListModes);
        if (!charge(1)) return;
        glNewList(name, mode);
        refresh_list_index();
        return;
      }
      case GlOp::EndList:
        if (!charge(1)) return;
        glEndList();
        refresh_list_index();
        return;
      case GlOp::CallList:
        return call_list();
      case GlOp::CallLists:
        return call_lists();
      case GlOp::ListMisc: {
        const std::uint8_t b = in_.byte();
        switch (b % 4) {
          case 0: {
            const std::uint8_t c = in_.byte();
            const GLsizei range = c % 4 == 0   ? in_.integer()
                                  : c % 4 == 1 ? in_.u16() % 4097
                                               : in_.byte() % 8;
            // glGenLists makes `range` lists: the program asks for at most 4096.
            if (range > 4096) return (void)skip();
            if (charge(1 + std::max(range, 0) / 16)) glGenLists(range);
            return;
          }
          case 1: {
            const GLuint list = list_name();
            const GLsizei range = (in_.byte() & 1) ? in_.byte() % 16 : in_.integer();
            if (charge(1)) glDeleteLists(list, range);
            return;
          }
          case 2:
            if (charge(1)) glIsList(list_name());
            return;
          default:
            if (charge(1)) glListBase(list_name());
            return;
        }
      }
      case GlOp::PushPopAttrib: {
        const std::uint8_t b = in_.byte();
        const int n = 1 + (b >> 1) % 20;
        const GLbitfield mask = in_.pick(kGlAttribMasks);
        if (!charge(4 * n)) return (void)skip();
        for (int i = 0; i < n; ++i) (b & 1) ? glPushAttrib(mask) : glPopAttrib();
        return;
      }
      case GlOp::PushPopClientAttrib: {
        const std::uint8_t b = in_.byte();
        const int n = 1 + (b >> 1) % 20;
        const GLbitfield mask = in_.pick(kGlClientAttribMasks);
        view_.valid = false;
        if (!charge(2 * n)) return (void)skip();
        for (int i = 0; i < n; ++i) (b & 1) ? glPushClientAttrib(mask) : glPopClientAttrib();
        return;
      }
      case GlOp::ReadPixels: {
        const GLint x = in_.integer(), y = in_.integer();
        const auto size = [&]() -> GLsizei {
          const std::uint8_t c = in_.byte();
          if (c % 8 == 7) return (c & 8) ? -1 : std::numeric_limits<GLsizei>::min();
          return c % (kGlMaxReadSize + 1);
        };
        const GLsizei w = size(), h = size();
        const GLenum format = in_.pick(kGlReadFormats), type = in_.pick(kGlReadTypes);
        if (charge(2 + std::max(w, 0) * std::max(h, 0) / 64.0))
          glReadPixels(x, y, w, h, format, type, readback_.data());
        return;
      }
      case GlOp::PixelStore: {
        const std::uint8_t b = in_.byte();
        const GLenum pname = in_.pick(kGlPixelStoreParams);
        if (!charge(1)) return;
        if (b & 1) {
          const GLint v = is_pack_layout(pname) ? pack_value() : in_.integer();
          return glPixelStorei(pname, v);
        }
        const GLfloat v = is_pack_layout(pname)
                              ? static_cast<GLfloat>(pack_value()) + ((b & 2) ? 0.25f : 0.0f)
                              : in_.real();
        return glPixelStoref(pname, v);
      }
      case GlOp::GetState: {
        const std::uint8_t b = in_.byte();
        const GLenum pname = in_.pick(kGlStateNames);
        if (!charge(1)) return;
        switch (b % 4) {
          case 0: {
            std::array<GLboolean, 32> out{};
            return glGetBooleanv(pname, out.data());
          }
          case 1: {
            std::array<GLint, 32> out{};
            return glGetIntegerv(pname, out.data());
          }
          case 2: {
            std::array<GLfloat, 32> out{};
            return glGetFloatv(pname, out.data());
          }
          default: {
            std::array<GLdouble, 32> out{};
            return glGetDoublev(pname, out.data());
          }
        }
      }
      case GlOp::GetLightMaterial: {
        const std::uint8_t b = in_.byte();
        std::array<GLfloat, 32> f{};
        std::array<GLint, 32> i{};
        if (!charge(1)) return;
        if (b % 4 < 2) {
          const GLenum light = in_.pick(kGlLights), pname = in_.pick(kGlLightParams);
          if (b % 4 == 0) return glGetLightfv(light, pname, f.data());
          return glGetLightiv(light, pname, i.data());
        }
        const GLenum face = in_.pick(kGlFaces), pname = in_.pick(kGlMaterialParams);
        if (b % 4 == 2) return glGetMaterialfv(face, pname, f.data());
        return glGetMaterialiv(face, pname, i.data());
      }
      case GlOp::GetMisc: {
        const std::uint8_t b = in_.byte();
        if (!charge(1)) return;
        if (b % 3 == 0) {
          void* p = nullptr;
          return glGetPointerv(in_.pick(kGlPointerNames), &p);
        }
        if (b % 3 == 1) {
          const GLubyte* s = glGetString(in_.pick(kGlStrings));
          if (s != nullptr)
            sink_ = sink_ + static_cast<unsigned>(std::strlen(reinterpret_cast<const char*>(s)));
          return;
        }
        std::array<GLdouble, 16> out{};
        return glGetClipPlane(in_.pick(kGlClipPlanes), out.data());
      }
      case GlOp::GetError: {
        const int n = 1 + in_.byte() % 4;
        for (int i = 0; i < n; ++i) {
          const GLenum e = glGetError();
          if (!is_gl_error_code(e) && result_.problem.empty())
            result_.problem = "glGetError returned a value that is no GL error code";
        }
        return;
      }
      case GlOp::FinishFlush:
        if (charge(2)) (in_.byte() & 1) ? glFinish() : glFlush();
        return;
      case GlOp::MakeCurrent:
        return make_current();
      case GlOp::CreateContext:
        return create_context();
      case GlOp::DestroyContext: {
        const int slot = in_.byte() & 1;
        OSMesaDestroyContext(ctx_[slot]);
        ctx_[slot] = nullptr;
        graphs_[slot] = ListGraph{};
        refresh_current();
        return;
      }
      case GlOp::OsMesaPixelStore: {
        static constexpr std::array<GLenum, 3> kNames = {OSMESA_ROW_LENGTH, OSMESA_Y_UP, 0x12};
        const GLint pname = static_cast<GLint>(in_.pick(kNames));
        // Rows longer than kGlMaxRowLength would need more than the program's buffers.
        const GLint v = pname == OSMESA_ROW_LENGTH ? row_length_value() : in_.integer();
        OSMesaPixelStore(pname, v);
        return;
      }
      case GlOp::OsMesaQueries:
        return osmesa_queries();
      case GlOp::Count:
        return;
    }
  }

  void vertex() {
    const std::uint8_t v = in_.byte();
    const int form = (v % 3) + ((v / 3) & 1) * 3;  // 2, 3, 4 components; then the v forms
    if (!charge(4)) return;
    switch ((v / 6) % 4) {
      case 0: {
        const auto a = values<GLshort>(4);
        return gl_detail::dispatch(
            form, a.data(), [](auto p) { glVertex2s(p[0], p[1]); },
            [](auto p) { glVertex3s(p[0], p[1], p[2]); },
            [](auto p) { glVertex4s(p[0], p[1], p[2], p[3]); }, glVertex2sv, glVertex3sv,
            glVertex4sv);
      }
      case 1: {
        const auto a = values<GLint>(4);
        return gl_detail::dispatch(
            form, a.data(), [](auto p) { glVertex2i(p[0], p[1]); },
            [](auto p) { glVertex3i(p[0], p[1], p[2]); },
            [](auto p) { glVertex4i(p[0], p[1], p[2], p[3]); }, glVertex2iv, glVertex3iv,
            glVertex4iv);
      }
      case 2: {
        const auto a = values<GLfloat>(4);
        return gl_detail::dispatch(
            form, a.data(), [](auto p) { glVertex2f(p[0], p[1]); },
            [](auto p) { glVertex3f(p[0], p[1], p[2]); },
            [](auto p) { glVertex4f(p[0], p[1], p[2], p[3]); }, glVertex2fv, glVertex3fv,
            glVertex4fv);
      }
      default: {
        const auto a = values<GLdouble>(4);
        return gl_detail::dispatch(
            form, a.data(), [](auto p) { glVertex2d(p[0], p[1]); },
            [](auto p) { glVertex3d(p[0], p[1], p[2]); },
            [](auto p) { glVertex4d(p[0], p[1], p[2], p[3]); }, glVertex2dv, glVertex3dv,
            glVertex4dv);
      }
    }
  }

#define SOFTGL_FUZZ_COLOR(S, T)                                                               \
  {                                                                                           \
    const auto a = values<T>(4);                                                              \
    return gl_detail::dispatch(                                                               \
        form, a.data(), [](auto p) { glColor3##S(p[0], p[1], p[2]); },                        \
        [](auto p) { glColor4##S(p[0], p[1], p[2], p[3]); }, glColor3##S##v, glColor4##S##v); \
  }
  void color() {
    const std::uint8_t v = in_.byte();
    const int form = v % 4;  // 3, 4 components; then the v forms
    if (!charge(1)) return;
    switch ((v / 4) % 8) {
      case 0:
        SOFTGL_FUZZ_COLOR(b, GLbyte)
      case 1:
        SOFTGL_FUZZ_COLOR(s, GLshort)
      case 2:
        SOFTGL_FUZZ_COLOR(i, GLint)
      case 3:
        SOFTGL_FUZZ_COLOR(f, GLfloat)
      case 4:
        SOFTGL_FUZZ_COLOR(d, GLdouble)
      case 5:
        SOFTGL_FUZZ_COLOR(ub, GLubyte)
      case 6:
        SOFTGL_FUZZ_COLOR(us, GLushort)
      default:
        SOFTGL_FUZZ_COLOR(ui, GLuint)
    }
  }
#undef SOFTGL_FUZZ_COLOR

#define SOFTGL_FUZZ_NORMAL(S, T)                                                          \
  {                                                                                       \
    const auto a = values<T>(3);                                                          \
    return gl_detail::dispatch(                                                           \
        form, a.data(), [](auto p) { glNormal3##S(p[0], p[1], p[2]); }, glNormal3##S##v); \
  }
  void normal() {
    const std::uint8_t v = in_.byte();
    const int form = v % 2;
    if (!charge(1)) return;
    switch ((v / 2) % 5) {
      case 0:
        SOFTGL_FUZZ_NORMAL(b, GLbyte)
      case 1:
        SOFTGL_FUZZ_NORMAL(s, GLshort)
      case 2:
        SOFTGL_FUZZ_NORMAL(i, GLint)
      case 3:
        SOFTGL_FUZZ_NORMAL(f, GLfloat)
      default:
        SOFTGL_FUZZ_NORMAL(d, GLdouble)
    }
  }
#undef SOFTGL_FUZZ_NORMAL

#define SOFTGL_FUZZ_TEXCOORD(S, T)                                                 \
  {                                                                                \
    const auto a = values<T>(4);                                                   \
    return gl_detail::dispatch(                                                    \
        form, a.data(), [](auto p) { glTexCoord1##S(p[0]); },                      \
        [](auto p) { glTexCoord2##S(p[0], p[1]); },                                \
        [](auto p) { glTexCoord3##S(p[0], p[1], p[2]); },                          \
        [](auto p) { glTexCoord4##S(p[0], p[1], p[2], p[3]); }, glTexCoord1##S##v, \
        glTexCoord2##S##v, glTexCoord3##S##v, glTexCoord4##S##v);                  \
  }
  void texcoord() {
    const std::uint8_t v = in_.byte();
    const int form = v % 8;
    if (!charge(1)) return;
    switch ((v / 8) % 4) {
      case 0:
        SOFTGL_FUZZ_TEXCOORD(s, GLshort)
      case 1:
        SOFTGL_FUZZ_TEXCOORD(i, GLint)
      case 2:
        SOFTGL_FUZZ_TEXCOORD(f, GLfloat)
      default:
        SOFTGL_FUZZ_TEXCOORD(d, GLdouble)
    }
  }
#undef SOFTGL_FUZZ_TEXCOORD

#define SOFTGL_FUZZ_RECT(S, T)                                             \
  {                                                                        \
    const auto a = values<T>(4);                                           \
    return gl_detail::dispatch(                                            \
        form, a.data(), [](auto p) { glRect##S(p[0], p[1], p[2], p[3]); }, \
        [](auto p) { glRect##S##v(p, p + 2); });                           \
  }
  void rect() {
    const std::uint8_t v = in_.byte();
    const int form = v % 2;
    if (!charge(20)) return (void)skip();
    switch ((v / 2) % 4) {
      case 0:
        SOFTGL_FUZZ_RECT(s, GLshort)
      case 1:
        SOFTGL_FUZZ_RECT(i, GLint)
      case 2:
        SOFTGL_FUZZ_RECT(f, GLfloat)
      default:
        SOFTGL_FUZZ_RECT(d, GLdouble)
    }
  }
#undef SOFTGL_FUZZ_RECT

  void load_matrix() {
    const std::uint8_t v = in_.byte();
    const int which = v % 9;
    if (which == 0) {
      if (charge(1)) glLoadIdentity();
      return;
    }
    const bool dbl = which % 2 == 0;
    const auto f = values<GLfloat>(dbl ? 0 : 16);
    const auto d = values<GLdouble>(dbl ? 16 : 0);
    if (!charge(1)) return;
    switch (which) {
      case 1:
        return glLoadMatrixf(f.data());
      case 2:
        return glLoadMatrixd(d.data());
      case 3:
        return glMultMatrixf(f.data());
      case 4:
        return glMultMatrixd(d.data());
      case 5:
        return glLoadTransposeMatrixf(f.data());
      case 6:
        return glLoadTransposeMatrixd(d.data());
      case 7:
        return glMultTransposeMatrixf(f.data());
      default:
        return glMultTransposeMatrixd(d.data());
    }
  }

  double vertex_cost(std::int64_t n) const {
    return 20.0 + 4.0 * static_cast<double>(std::clamp<std::int64_t>(n, 0, 4096));
  }

  void draw_arrays() {
    const GLenum mode = in_.pick(kGlPrimitives);
    const std::uint8_t c = in_.byte();
    const GLint first = c % 4 < 2 ? 0 : c % 4 == 2 ? in_.byte() % 64 : in_.integer();
    const GLsizei n = count();
    // An erroneous call (negative first or count, unknown mode) must read nothing.
    const bool reads = first >= 0 && n > 0 && mode <= GL_POLYGON;
    if (reads &&
        !client_reads_ok(static_cast<std::uint64_t>(first) + static_cast<std::uint64_t>(n) - 1))
      return (void)skip();
    if (!charge(vertex_cost(reads ? n : 0))) return (void)skip();
    glDrawArrays(mode, first, n);
  }

  void draw_elements() {
    const std::uint8_t b = in_.byte();
    const GLenum mode = in_.pick(kGlPrimitives);
    const GLenum type = in_.pick(kGlIndexTypes);
    GLsizei n = count();
    const GLuint start = static_cast<GLuint>(in_.integer()),
                 end = static_cast<GLuint>(in_.integer());
    const bool valid_type =
        type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
    const std::size_t size = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
    const void* indices = nullptr;
    std::uint64_t max_index = 0;
    if (element_buffer_bound()) {
      // An offset into the element array buffer; its values are the buffer's.
      indices = reinterpret_cast<const void*>(
          static_cast<std::uintptr_t>((b & 2) ? in_.u64() : in_.byte() * size));
      max_index = size == 1 ? 0xffu : size == 2 ? 0xffffu : 0xffffffffu;
    } else {
      // The program's own index array, holding the n indices it names.
      if (n > 0) n = std::min<GLsizei>(n, static_cast<GLsizei>(indices_.size() / size));
      const bool small = b & 4;
      for (GLsizei i = 0; i < std::max(n, 0); ++i) {
        const std::uint32_t index = small ? in_.byte() % 32 : in_.u32();
        const std::uint32_t stored = size == 1   ? index & 0xffu
                                     : size == 2 ? index & 0xffffu
                                                 : index;
        max_index = std::max<std::uint64_t>(max_index, stored);
        std::memcpy(&indices_[static_cast<std::size_t>(i) * size], &stored, size);  // little endian
      }
      indices = indices_.data();
    }
    const bool reads = n > 0 && mode <= GL_POLYGON && valid_type && (!(b & 1) || end >= start);
    if (reads && !client_reads_ok(max_index)) return (void)skip();
    if (!charge(vertex_cost(reads ? n : 0))) return (void)skip();
    if (b & 1)
      glDrawRangeElements(mode, start, end, n, type, indices);
    else
      glDrawElements(mode, n, type, indices);
  }

  void gen_delete_buffers() {
    const std::uint8_t b = in_.byte();
    std::array<GLuint, 16> names{};
    const std::uint8_t c = in_.byte();
    const GLsizei n = c % 8 == 7 ? ((c & 8) ? -1 : std::numeric_limits<GLsizei>::min())
                                 : static_cast<GLsizei>(c % 17);
    if (!charge(1 + std::max(n, 0))) return;
    if (b % 3 == 0) {
      glGenBuffers(n, names.data());
      for (GLsizei i = 0; i < n; ++i)
        if (generated_.size() < 64) generated_.push_back(names[static_cast<std::size_t>(i)]);
      return;
    }
    if (b % 3 == 1) {
      for (GLsizei i = 0; i < std::max(n, 0); ++i)
        names[static_cast<std::size_t>(i)] = buffer_name();
      view_.valid = false;
      glDeleteBuffers(n, names.data());
      return;
    }
    glIsBuffer(buffer_name());
  }

  void call_list() {
    const GLuint name = list_name();
    gl_detail::ListGraph* g = graph();
    if (g != nullptr) {
      // While compiling, the call goes into the list (and may run now: COMPILE_AND_EXECUTE).
      if (g->compiling != 0) g->nodes[g->compiling].calls.push_back(name);
      const double cost = g->cost(name, false);
      if (!charge(cost, false)) {
        if (g->compiling != 0) g->nodes[g->compiling].calls.pop_back();
        return (void)skip();
      }
    }
    glCallList(name);
  }

  void call_lists() {
    const std::uint8_t c = in_.byte();
    const GLsizei n = c % 8 == 7
                          ? ((c & 8) ? -1 : static_cast<GLsizei>(in_.byte() % kGlMaxCallLists))
                      : c % 8 == 6 ? static_cast<GLsizei>(in_.byte() % kGlMaxCallLists)
                                   : static_cast<GLsizei>(c % 8);
    const GLenum type = in_.pick(kGlListTypes);
    // The names, as bytes: GL reads n elements of `type`, at most 4 bytes each.
    for (std::size_t i = 0; i < static_cast<std::size_t>(std::max(n, 0)) * 4; ++i)
      names_[i] = (c & 0x20) ? in_.byte() : (i % 4 == 0 || (c & 0x10)) ? in_.byte() % 10 : 0;
    gl_detail::ListGraph* g = graph();
    if (g != nullptr && n > 0) {
      if (g->compiling != 0) g->nodes[g->compiling].any_calls += n;
      const double cost = static_cast<double>(n) * g->cost(0, true);
      if (!charge(cost, false)) {
        if (g->compiling != 0) g->nodes[g->compiling].any_calls -= n;
        return (void)skip();
      }
    }
    glCallLists(n, type, names_.data());
  }

  void make_current() {
    const std::uint8_t b = in_.byte();
    const int slot = b & 1;
    std::uint8_t* buffer = pixels_[(b >> 1) & 1].data() + ((b & 4) ? 1 : 0);
    if ((b & 0x18) == 0x18) buffer = nullptr;
    const GLenum type = (b & 0x20) ? in_.pick(kGlReadTypes) : GL_UNSIGNED_BYTE;
    // Sizes the buffer holds (1..32), or ones OSMesa must refuse (0, negative, beyond 16384).
    const auto size = [&]() -> GLsizei {
      const std::uint8_t c = in_.byte();
      if (c % 8 != 7) return 1 + c % kGlSize;
      static constexpr std::array<GLsizei, 5> kBad = {
          0, -1, 16385, std::numeric_limits<GLsizei>::max(), std::numeric_limits<GLsizei>::min()};
      return kBad[in_.byte() % kBad.size()];
    };
    const GLsizei w = size(), h = size();
    if (b & 0x40)
      OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // release
    else if (ctx_[slot] != nullptr)
      OSMesaMakeCurrent(ctx_[slot], buffer, type, w, h);
    refresh_current();
  }

  void create_context() {
    const std::uint8_t b = in_.byte();
    const int slot = b & 1;
    OSMesaDestroyContext(ctx_[slot]);
    ctx_[slot] = nullptr;
    graphs_[slot] = gl_detail::ListGraph{};
    const OSMesaContext share = (b & 2) ? ctx_[1 - slot] : nullptr;
    const GLenum format = in_.pick(kOsMesaFormats);
    switch ((b >> 2) % 3) {
      case 0:
        ctx_[slot] = OSMesaCreateContext(format, share);
        break;
      case 1: {
        const auto bits = [&]() -> GLint {
          const std::uint8_t c = in_.byte();
          return c % 4 == 3 ? in_.integer() : (c % 4) * 8 * (c % 2 + 1);
        };
        const GLint depth = bits(), stencil = bits(), accum = bits();
        ctx_[slot] = OSMesaCreateContextExt(format, depth, stencil, accum, share);
        break;
      }
      default: {
        std::array<int, 20> attribs{};  // pairs, then 0, 0
        const int pairs = in_.byte() % 9;
        for (int i = 0; i < pairs; ++i) {
          const auto key = static_cast<int>(in_.pick(kOsMesaAttribs));
          const std::uint8_t c = in_.byte();
          const int value = c % 4 == 0   ? static_cast<int>(in_.pick(kOsMesaFormats))
                            : c % 4 == 1 ? (c & 4 ? OSMESA_COMPAT_PROFILE : OSMESA_CORE_PROFILE)
                                         : in_.integer();
          attribs[static_cast<std::size_t>(2 * i)] = key;
          attribs[static_cast<std::size_t>(2 * i + 1)] = value;
        }
        ctx_[slot] = OSMesaCreateContextAttribs(attribs.data(), share);
        break;
      }
    }
    refresh_current();
  }

  void osmesa_queries() {
    const std::uint8_t b = in_.byte();
    const OSMesaContext c = (b & 8) ? nullptr : ctx_[(b >> 4) & 1];
    switch (b % 5) {
      case 0: {
        std::array<GLint, 4> out{};
        OSMesaGetIntegerv(static_cast<GLint>(in_.pick(kOsMesaGetNames)), out.data());
        return;
      }
      case 1: {
        GLint w = 0, h = 0, format = 0;
        void* buffer = nullptr;
        OSMesaGetColorBuffer(c, &w, &h, &format, &buffer);
        return;
      }
      case 2: {
        GLint w = 0, h = 0, bytes = 0;
        void* buffer = nullptr;
        if (OSMesaGetDepthBuffer(c, &w, &h, &bytes, &buffer) && buffer != nullptr && w > 0 &&
            h > 0 && bytes > 0) {
          // The program reads the whole snapshot it was handed.
          const auto* p = static_cast<const std::uint8_t*>(buffer);
          unsigned sum = 0;
          const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
                                static_cast<std::size_t>(bytes);
          for (std::size_t i = 0; i < n; ++i) sum += p[i];
          sink_ = sink_ + sum;
        }
        return;
      }
      case 3:
        sink_ = sink_ + (OSMesaGetCurrentContext() != nullptr);
        return;
      default: {
        const char* name = kOsMesaProcNames[in_.byte() % kOsMesaProcNames.size()];
        char own[17] = {};
        if (b & 0x20) {
          for (char& ch : own) ch = static_cast<char>(in_.byte());
          own[16] = '\0';
          name = own;
        }
        OSMesaGetProcAddress(name);
        return;
      }
    }
  }

  // The program's memory, kept for the thread (fresh pages for every input cost more than the
  // calls) and reset by the constructor. Each buffer is a vector of its exact size, so that
  // AddressSanitizer sees a read or write past its end.
  struct Memory {
    std::vector<std::uint8_t> arena = std::vector<std::uint8_t>(kGlArenaBytes);
    std::vector<std::uint8_t> pattern = std::vector<std::uint8_t>(kGlArenaBytes);
    std::vector<std::uint8_t> indices = std::vector<std::uint8_t>(kGlIndexBytes);
    std::vector<std::uint8_t> names = std::vector<std::uint8_t>(kGlMaxCallLists * 4);
    std::vector<std::uint8_t> readback = std::vector<std::uint8_t>(kGlReadBytes);
    std::vector<std::uint8_t> scratch = std::vector<std::uint8_t>(kGlArenaBytes);
    // OSMesaMakeCurrent buffers: kGlSize rows of kGlMaxRowLength RGBA pixels, and 1 byte more
    // for the unaligned start.
    std::array<std::vector<std::uint8_t>, 2> pixels = {
        std::vector<std::uint8_t>(static_cast<std::size_t>(kGlMaxRowLength) * kGlSize * 4 + 8),
        std::vector<std::uint8_t>(static_cast<std::size_t>(kGlMaxRowLength) * kGlSize * 4 + 8)};
    Memory() {
      for (std::size_t i = 0; i + 4 <= pattern.size(); i += 4) {
        const float f = static_cast<float>(static_cast<int>((i / 4 * 37) % 256) - 128) / 128.0f;
        std::memcpy(&pattern[i], &f, 4);
      }
    }
  };
  static Memory& memory() {
    static thread_local Memory m;
    return m;
  }

  GlBytes in_;
  std::FILE* trace_;
  [[maybe_unused]] bool workarounds_;  // no finding is open
  Memory& memory_;
  GlRunResult result_;
  std::vector<std::uint8_t>& arena_;  // client arrays and buffer data
  std::vector<std::uint8_t>& indices_;
  std::vector<std::uint8_t>& names_;  // glCallLists
  std::vector<std::uint8_t>& readback_;
  std::vector<std::uint8_t>& scratch_;  // glGetBufferSubData
  std::array<std::vector<std::uint8_t>, 2>& pixels_;
  std::array<OSMesaContext, 2> ctx_{};
  std::array<gl_detail::ListGraph, 2> graphs_;
  std::vector<GLuint> generated_;
  gl_detail::ArraysView view_;
  int cur_ = -1;
  bool begun_ = false;  // a glBegin without its glEnd yet (as far as the program knows)
  double work_ = 0.0;
  volatile unsigned sink_ = 0;  // what the program read, so that the reads stay
};

// Runs one input: a fresh context (and whatever the input makes), destroyed at the end, so
// that inputs are independent and replay identically.
inline GlRunResult run_gl(const std::uint8_t* data, std::size_t size,
                          const GlRunOptions& options = {}) {
  GlFuzz fuzz(data, size, options);
  return fuzz.run();
}

}  // namespace softgl::fuzz
