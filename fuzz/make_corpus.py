#!/usr/bin/env python3
"""Writes the seed corpora of fuzz/corpus/<target>/ (committed; rerun after changing the input
format of fuzz/fuzz_entries.hpp). Seeds are small valid inputs of each kind plus broken ones, so
that the fuzzer starts from every parser's interesting paths instead of random bytes."""
import base64
import json
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
EXT = {"obj": 0, "stl": 1, "ply": 2, "gltf": 3, "glb": 4, "3ds": 5, "off": 6}


def write(target, name, data):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def model(name, ext, body, shading=0, scanline=False):
    """byte 0: extension index + 7 * shading (+ 0x80 for the scanline rasterizer)."""
    first = EXT[ext] + 7 * shading + (0x80 if scanline else 0)
    write("fuzz_model_import", name, bytes([first]) + (body.encode() if isinstance(body, str) else body))


# --- OBJ
model("tri.obj", "obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
model("quad_normals.obj", "obj",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nf 1/1/1 2/1/1 3/1/1 4/1/1\n", 2)
model("negative_index.obj", "obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n", 1, True)
model("index_out_of_range.obj", "obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
model("index_zero.obj", "obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
model("nan.obj", "obj", "v 0 0 0\nv nan 0 0\nv 0 1e39 0\nv 1 1 0\nf 1 2 3\nf 1 4 3\n")
model("groups_mtl.obj", "obj",
      "mtllib none.mtl\no a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\nl 1 2\np 3\n")

# --- STL
model("tri_ascii.stl", "stl",
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid t\n")
tri = struct.pack("<12f", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\0\0"
model("tri_binary.stl", "stl", b"\0" * 80 + struct.pack("<I", 1) + tri, 1)
model("billion_binary.stl", "stl", b"\0" * 80 + struct.pack("<I", 1_000_000_000) + tri)
model("truncated_binary.stl", "stl", b"\0" * 80 + struct.pack("<I", 2) + tri[:30])

# --- PLY
ply_ascii = ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
             "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
             "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
             "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n")
model("tri_ascii.ply", "ply", ply_ascii, 1)
ply_head = ("ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\n"
            "property float y\nproperty float z\nelement face {}\n"
            "property list uchar int vertex_indices\nend_header\n")
ply_body = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<B3i", 3, 0, 1, 2)
model("tri_binary.ply", "ply", ply_head.format(3, 1).encode() + ply_body, 2)
model("billion_binary.ply", "ply", ply_head.format(4_000_000_000, 1).encode() + ply_body)
model("bad_face_index.ply", "ply",
      ply_head.format(3, 1).encode() + ply_body[:36] + struct.pack("<B3i", 3, 0, 1, 70000))

# --- OFF
model("tri.off", "off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
model("huge_count.off", "off", "OFF\n353535235358 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")

# --- glTF 2.0 and GLB: one triangle, positions and 16-bit indices in one buffer.
positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
indices = struct.pack("<3H", 0, 1, 2) + b"\0\0"
buffer = positions + indices


def gltf_json(uri):
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": len(buffer)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
    }
    if uri is not None:
        doc["buffers"][0]["uri"] = uri
    return doc


embedded = "data:application/octet-stream;base64," + base64.b64encode(buffer).decode()
model("tri_embedded.gltf", "gltf", json.dumps(gltf_json(embedded)))
model("missing_buffer.gltf", "gltf", json.dumps(gltf_json("no_such_file.bin")))
wrong = gltf_json(embedded)
wrong["accessors"][0]["type"] = "SCALAR"
wrong["accessors"][1]["componentType"] = 5126
model("wrong_types.gltf", "gltf", json.dumps(wrong))


def glb(doc, binary):
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


model("tri.glb", "glb", glb(gltf_json(None), buffer), 2)
model("short_bin.glb", "glb", glb(gltf_json(None), buffer[:20]))


# --- 3DS: MAIN3DS > EDIT3DS > EDIT_OBJECT "tri" > OBJ_TRIMESH > VERTICES, FACES.
def chunk(tag, payload):
    return struct.pack("<HI", tag, 6 + len(payload)) + payload


verts = chunk(0x4110, struct.pack("<H9f", 3, 0, 0, 0, 1, 0, 0, 0, 1, 0))
faces = chunk(0x4120, struct.pack("<H4H", 1, 0, 1, 2, 0))
obj = chunk(0x4000, b"tri\0" + chunk(0x4100, verts + faces))
model("tri.3ds", "3ds", chunk(0x4D4D, chunk(0x0002, struct.pack("<I", 3)) + chunk(0x3D3D, obj)), 1)
big_faces = chunk(0x4120, struct.pack("<H4H", 65535, 0, 1, 2, 0))
model("bad_faces.3ds", "3ds",
      chunk(0x4D4D, chunk(0x3D3D, chunk(0x4000, b"tri\0" + chunk(0x4100, verts + big_faces)))))


# --- fuzz_pipeline: the byte layout of decode_pipeline_input.
def f32(*values):
    return struct.pack("<%df" % len(values), *values)


def draw(name, primitive=4, modes=0x08, depth=0, vp=0x00, vp_extra=b"", point=0,
         modelview=b"\0", projection=b"\0", light=b"", stream=0x06, vertices=(), index_bytes=b"",
         extra=b""):
    body = bytes([primitive, modes, depth, vp]) + vp_extra
    body += bytes([point]) if not vp & 0x10 else b""
    body += modelview + projection + light
    body += bytes([stream, len(vertices)]) + b"".join(vertices) + index_bytes + extra
    write("fuzz_pipeline", name, body)


red, green, blue = f32(1, 0, 0, 1), f32(0, 1, 0, 1), f32(0, 0, 1, 1)
tri = [f32(-0.8, -0.8, 0, 1) + red, f32(0.8, -0.6, 0, 1) + green, f32(0, 0.9, 0, 1) + blue]
draw("gouraud_triangle", vertices=tri)
draw("flat_fan_culled", primitive=6, modes=0x01, vertices=tri + [f32(-0.9, 0.5, 0.2, 1) + red])
draw("strip_indexed", primitive=5, stream=0x16, vertices=tri + [f32(0.9, 0.9, 0.5, 1) + red],
     index_bytes=bytes([5, 0, 1, 2, 3, 1]))
draw("quads_depth", primitive=7, depth=0x03 | (3 << 2),
     vertices=[f32(-1, -1, 0.5, 1) + red, f32(1, -1, 0.5, 1) + red, f32(1, 1, -0.5, 1) + green,
               f32(-1, 1, -0.5, 1) + blue])
draw("lines_loop", primitive=3, vertices=tri)
draw("points_size4", primitive=0, point=3, vertices=tri)
# Perspective: the third vertex is behind the eye, so the triangle is clipped at the near plane.
persp = bytes([2]) + f32(1.5, 2, -1.2, -0.22)
draw("perspective_near_clip", modelview=bytes([1]) + f32(1, 1, 1, 0, 0, -3), projection=persp,
     stream=0x05, vertices=[f32(-1, -1, 0) + red, f32(1, -1, 0) + green, f32(0, 1, 4) + blue])
# Phong with a positional light and normals (stream 0x0e: xyzw, colours, normals).
draw("phong_lit", modes=0x10 | 0x20, light=f32(0, 0, 2, 1) + bytes([0x02]) + f32(1, 0.1, 0.01) + bytes([32]),
     stream=0x0e, vertices=[t + f32(0, 0, 1) for t in tri])
draw("huge_coordinates", vertices=[f32(-1e30, -1e30, 0, 1) + red, f32(3e30, -1e30, 0, 1) + red,
                                   f32(-1e30, 3e30, 0, 1) + red])
draw("nan_and_w0", vertices=[f32(float("nan"), 0, 0, 1) + red, f32(1, 0, 0, 0) + red,
                             f32(0, 1, 0, 1) + red] + tri)
draw("index_out_of_range", stream=0x16, vertices=tri, index_bytes=bytes([3, 0, 1, 3]))
draw("raw_index_max", stream=0x96, vertices=tri, index_bytes=bytes([3]) + b"\xff" * 12)
draw("huge_viewport", vp=0x80, vp_extra=struct.pack("<4H", 16383, 16383, 65535, 0),
     vertices=tri)
draw("small_viewport_scissor", vp=0x60, vp_extra=bytes([20, 10, 50, 40, 6, 4, 10, 8]),
     vertices=tri)


# --- fuzz_gl: the byte layout of fuzz/fuzz_gl_entry.hpp (GlFuzz). A header byte (the first
# context: bits 0-1 format RGBA/RGBA/BGRA/RGB, 4 no depth buffer, 8 an unaligned buffer,
# 16 OSMESA_Y_UP 0), then operations: an opcode byte and its arguments.
GL_OPS = ["Begin", "End", "Vertex", "VertexBurst", "Color", "Normal", "TexCoord", "Rect",
          "MatrixMode", "LoadMatrix", "PushPopMatrix", "Transform", "FrustumOrtho",
          "EnableDisable", "IsEnabled", "Light", "LightModel", "Material", "ColorMaterial",
          "ShadeCullFront", "PolygonModeOffset", "LineWidthPointSize", "ViewportScissor",
          "DepthRangeClearValues", "Clear", "FragmentFuncs", "BlendColorEquation", "ClipPlane",
          "Fog", "DrawReadBuffer", "Hint", "ArrayPointer", "ClientState", "InterleavedArrays",
          "FillArena", "DrawArrays", "DrawElements", "ArrayElement", "GenDeleteBuffers",
          "BindBuffer", "BufferData", "BufferSubData", "MapBuffer", "BufferQuery", "NewList",
          "EndList", "CallList", "CallLists", "ListMisc", "PushPopAttrib", "PushPopClientAttrib",
          "ReadPixels", "PixelStore", "GetState", "GetLightMaterial", "GetMisc", "GetError",
          "FinishFlush", "MakeCurrent", "CreateContext", "DestroyContext", "OsMesaPixelStore",
          "OsMesaQueries"]

GL = dict(
    POINTS=0, LINES=1, LINE_LOOP=2, LINE_STRIP=3, TRIANGLES=4, TRIANGLE_STRIP=5, TRIANGLE_FAN=6,
    QUADS=7, QUAD_STRIP=8, POLYGON=9, BYTE=0x1400, UNSIGNED_BYTE=0x1401, SHORT=0x1402,
    UNSIGNED_SHORT=0x1403, INT=0x1404, UNSIGNED_INT=0x1405, FLOAT=0x1406, DOUBLE=0x140A,
    MODELVIEW=0x1700, PROJECTION=0x1701, TEXTURE=0x1702, FRONT=0x0404, BACK=0x0405,
    FRONT_AND_BACK=0x0408, NONE=0, DEPTH_TEST=0x0B71, CULL_FACE=0x0B44, LIGHTING=0x0B50,
    LIGHT0=0x4000, LIGHT1=0x4001, BLEND=0x0BE2, SCISSOR_TEST=0x0C11, ALPHA_TEST=0x0BC0,
    FOG=0x0B60, COLOR_MATERIAL=0x0B57, NORMALIZE=0x0BA1, CLIP_PLANE0=0x3000,
    POLYGON_OFFSET_FILL=0x8037, AMBIENT=0x1200, DIFFUSE=0x1201, SPECULAR=0x1202,
    POSITION=0x1203, SPOT_DIRECTION=0x1204, SPOT_EXPONENT=0x1205, SPOT_CUTOFF=0x1206,
    CONSTANT_ATTENUATION=0x1207, LINEAR_ATTENUATION=0x1208, EMISSION=0x1600, SHININESS=0x1601,
    AMBIENT_AND_DIFFUSE=0x1602, LIGHT_MODEL_TWO_SIDE=0x0B52, LIGHT_MODEL_AMBIENT=0x0B53,
    LIGHT_MODEL_LOCAL_VIEWER=0x0B51, FLAT=0x1D00, SMOOTH=0x1D01, PHONG_WIN=0x80EA, CW=0x0900,
    CCW=0x0901, POINT=0x1B00, LINE=0x1B01, FILL=0x1B02, LEQUAL=0x0203, GREATER=0x0204,
    ALWAYS=0x0207, SRC_ALPHA=0x0302, ONE_MINUS_SRC_ALPHA=0x0303, ONE=1, FUNC_ADD=0x8006,
    MAX=0x8008, FUNC_REVERSE_SUBTRACT=0x800B, FOG_MODE=0x0B65, FOG_DENSITY=0x0B62,
    FOG_START=0x0B63, FOG_END=0x0B64, FOG_COLOR=0x0B66, LINEAR=0x2601, EXP2=0x0801,
    PERSPECTIVE_CORRECTION_HINT=0x0C50, NICEST=0x1102, VERTEX_ARRAY=0x8074,
    NORMAL_ARRAY=0x8075, COLOR_ARRAY=0x8076, TEXTURE_COORD_ARRAY=0x8078, C4F_N3F_V3F=0x2A26,
    T2F_C4UB_V3F=0x2A29, V3F=0x2A21, ARRAY_BUFFER=0x8892, ELEMENT_ARRAY_BUFFER=0x8893,
    STATIC_DRAW=0x88E4, DYNAMIC_DRAW=0x88E8, READ_WRITE=0x88BA, WRITE_ONLY=0x88B9,
    BUFFER_SIZE=0x8764, BUFFER_MAPPED=0x88BC, COMPILE=0x1300, COMPILE_AND_EXECUTE=0x1301,
    ALL_ATTRIB_BITS=0x000FFFFF, CLIENT_ALL_ATTRIB_BITS=0xFFFFFFFF, ENABLE_BIT=0x2000,
    COLOR_BUFFER_BIT=0x4000, DEPTH_BUFFER_BIT=0x0100, RGBA=0x1908, RGB=0x1907,
    LUMINANCE_ALPHA=0x190A, DEPTH_COMPONENT=0x1902, BGRA=0x80E1, PACK_ALIGNMENT=0x0D05,
    PACK_ROW_LENGTH=0x0D02, PACK_SKIP_ROWS=0x0D03, PACK_SKIP_PIXELS=0x0D04,
    PACK_SWAP_BYTES=0x0D00, MODELVIEW_MATRIX=0x0BA6, VIEWPORT=0x0BA2, CURRENT_COLOR=0x0B00,
    LIST_INDEX=0x0B33, VERTEX_ARRAY_POINTER=0x808E, VERSION=0x1F02, EXTENSIONS=0x1F03,
    DEPTH_RANGE=0x0B70, ARRAY_BUFFER_BINDING=0x8894, LINE_WIDTH=0x0B21, TEXTURE_2D=0x0DE1,
    OSMESA_BGRA=0x1, OSMESA_RGB=0x1907, OSMESA_RGBA=0x1908, OSMESA_WIDTH=0x20,
    OSMESA_FORMAT_ATTRIB=0x22, OSMESA_DEPTH_BITS=0x30, OSMESA_PROFILE=0x33)


def op(name, *args):
    return bytes([GL_OPS.index(name)]) + b"".join(args)


def b(*values):
    return bytes(v & 0xFF for v in values)


def e(value):
    """Any enum or bitfield through the table's escape byte (0xf0 and above)."""
    return b"\xf0" + struct.pack("<I", value & 0xFFFFFFFF)


def r(x):
    """GlBytes::real, class 5: the float's bits."""
    return b"\x05" + struct.pack("<f", x)


def rd(x):
    """GlBytes::real_d, class 7: the double's bits."""
    return b"\x07" + struct.pack("<d", x)


def i32(x):
    """GlBytes::integer, class 5: the 32 bits."""
    return b"\x05" + struct.pack("<i", x)


def rs(*values):
    return b"".join(r(v) for v in values)


def vertex3f(x, y, z):  # form 1 (3 components), type 2 (float): 4 floats read
    return op("Vertex", b(1 + 6 * 2), rs(x, y, z, 1))


def color4f(*c):  # form 1 (4 components), type 3 (float)
    return op("Color", b(1 + 4 * 3), rs(*c))


def burst(points, colors=None):
    body = b(len(points) - 1, 1 if colors else 0)
    for k, p in enumerate(points):
        if colors:
            body += rs(*colors[k % len(colors)])
        body += rs(*p)
    return op("VertexBurst", body)


def enable(cap, on=True):
    return op("EnableDisable", b(1 if on else 0), e(cap))


def clear(mask):
    return op("Clear", e(mask))


def clear_color(*c):
    return op("DepthRangeClearValues", b(2), rs(*c))


def read_pixels(x, y, w, h, fmt, typ):
    return op("ReadPixels", i32(x), i32(y), b(w, h), e(fmt), e(typ))


def tri(z=0.0):
    return [(-0.8, -0.8, z), (0.8, -0.6, z), (0.0, 0.9, z)]


RED, GREEN, BLUE = (1, 0, 0), (0, 1, 0), (0, 0, 1)


def draw_tri(mode="TRIANGLES", points=None):
    return op("Begin", e(GL[mode])) + burst(points or tri(), [RED, GREEN, BLUE]) + op("End")


def gl_seed(name, header, *ops):
    write("fuzz_gl", name, bytes([header]) + b"".join(ops))


def buffer_name(n):  # class 1: 1 + byte % 8
    return b(1, n - 1)


def list_name(n):  # class 1: 1 + byte % 8
    return b(1, n - 1)


def array_pointer_arena(offset):
    return b(0) + struct.pack("<H", offset)


def array_pointer_offset(offset):  # needs a buffer bound to GL_ARRAY_BUFFER
    return b(1, offset)


def stride(s):  # class 1: byte % 64
    return b(1, s)


def count(n):  # n < 64: class 0
    return b(0, n) if n < 64 else b(5) + struct.pack("<H", n)


def fill_floats(at, values):
    return op("FillArena", b(1), struct.pack("<H", at), b(len(values) - 1), rs(*values))


def fill_bytes(at, data):
    return op("FillArena", b(0), struct.pack("<H", at), b(len(data) - 1), bytes(data))


gl_seed("immediate_triangles", 0x00,
        clear_color(0.2, 0.3, 0.4, 1), clear(GL["COLOR_BUFFER_BIT"] | GL["DEPTH_BUFFER_BIT"]),
        op("Begin", e(GL["TRIANGLES"])), color4f(1, 0, 0, 1), vertex3f(-0.9, -0.9, 0),
        color4f(0, 1, 0, 1), vertex3f(0.9, -0.6, 0), color4f(0, 0, 1, 1), vertex3f(-0.2, 0.9, 0),
        op("End"), draw_tri("TRIANGLE_FAN", tri() + [(-0.9, 0.5, 0.2)]),
        op("Rect", b(4), rs(-0.5, -0.5, 0.5, 0.5)),
        read_pixels(0, 0, 32, 32, GL["RGBA"], GL["UNSIGNED_BYTE"]), op("FinishFlush", b(1)))

gl_seed("every_primitive_and_polygon_mode", 0x00,
        *[draw_tri(m, tri() + [(0.9, 0.9, 0.5), (-0.9, 0.9, -0.5), (0.1, -0.9, 0)])
          for m in ["POINTS", "LINES", "LINE_LOOP", "LINE_STRIP", "TRIANGLE_STRIP", "QUADS",
                    "QUAD_STRIP", "POLYGON"]],
        op("Begin", e(10)), op("End"), op("Begin", e(0xFFFF)),
        op("PolygonModeOffset", b(1), e(GL["FRONT_AND_BACK"]), e(GL["LINE"])),
        op("LineWidthPointSize", b(1), r(3.0)), op("LineWidthPointSize", b(0), r(5.0)),
        draw_tri("QUADS", tri() + [(-0.9, 0.9, 0)]),
        op("PolygonModeOffset", b(1), e(GL["FRONT"]), e(GL["POINT"])), draw_tri(),
        op("LineWidthPointSize", b(1), r(-1.0)), op("LineWidthPointSize", b(0), r(1e6)),
        op("LineWidthPointSize", b(1), r(float("nan"))), draw_tri("LINE_LOOP"))

gl_seed("matrices_and_stacks", 0x00,
        op("MatrixMode", e(GL["PROJECTION"])), op("LoadMatrix", b(0)),
        op("FrustumOrtho", b(1), rd(-1), rd(1), rd(-1), rd(1), rd(1), rd(10)),
        op("MatrixMode", e(GL["MODELVIEW"])),
        op("Transform", b(0), rd(0), rd(0.1), rd(0), rd(-3)),
        op("Transform", b(5), rd(30), rd(0), rd(0), rd(1)),
        op("Transform", b(2), rd(0), rd(1.5), rd(1.5), rd(1)), draw_tri(),
        op("PushPopMatrix", b(1 + 2 * 39)), op("PushPopMatrix", b(0 + 2 * 39)),
        op("MatrixMode", e(GL["TEXTURE"])), op("PushPopMatrix", b(1 + 2 * 12)),
        op("MatrixMode", e(0x1800)), op("MatrixMode", e(GL["MODELVIEW"])),
        op("LoadMatrix", b(1), rs(float("nan"), 0, 0, 0, 0, float("inf"), 0, 0, 0, 0, 1e38, 0,
                                  0, 0, 0, 1)), draw_tri(),
        op("LoadMatrix", b(6), *[rd(v) for v in (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0)]),
        draw_tri(), op("LoadMatrix", b(0)),
        op("FrustumOrtho", b(0), rd(1), rd(1), rd(-1), rd(1), rd(1), rd(10)),
        op("FrustumOrtho", b(1), rd(-1), rd(1), rd(-1), rd(1), rd(0), rd(10)),
        op("FrustumOrtho", b(0), rd(-1e308), rd(1e308), rd(-1), rd(1), rd(-1), rd(1)),
        draw_tri())

gl_seed("lighting_and_materials", 0x00,
        enable(GL["LIGHTING"]), enable(GL["LIGHT0"]), enable(GL["LIGHT1"]),
        enable(GL["NORMALIZE"]),
        op("Light", b(2), e(GL["LIGHT0"]), e(GL["POSITION"]), b(0), rs(0, 0, 2, 1)),
        op("Light", b(2), e(GL["LIGHT0"]), e(GL["DIFFUSE"]), b(0), rs(1, 0.5, 0.2, 1)),
        op("Light", b(0), e(GL["LIGHT1"]), e(GL["SPOT_CUTOFF"]), r(30)),
        op("Light", b(0), e(GL["LIGHT1"]), e(GL["SPOT_CUTOFF"]), r(200)),
        op("Light", b(1), e(GL["LIGHT1"]), e(GL["SPOT_EXPONENT"]), i32(129)),
        op("Light", b(3), e(GL["LIGHT1"]), e(GL["SPOT_DIRECTION"]), b(0), i32(0), i32(0),
           i32(-1), i32(0)),
        op("Light", b(0), e(0x4008), e(GL["AMBIENT"]), r(1)),
        op("LightModel", b(0), e(GL["LIGHT_MODEL_TWO_SIDE"]), r(1)),
        op("LightModel", b(2), e(GL["LIGHT_MODEL_AMBIENT"]), b(0), rs(0.2, 0.2, 0.2, 1)),
        op("Material", b(0), e(GL["FRONT_AND_BACK"]), e(GL["SHININESS"]), r(64)),
        op("Material", b(0), e(GL["FRONT"]), e(GL["SHININESS"]), r(129)),
        op("Material", b(2), e(GL["BACK"]), e(GL["EMISSION"]), rs(0.1, 0, 0, 1)),
        op("ColorMaterial", e(GL["FRONT"]), e(GL["AMBIENT_AND_DIFFUSE"])),
        enable(GL["COLOR_MATERIAL"]), op("Normal", b(6), rs(0, 0, 1)),
        op("ShadeCullFront", b(0), e(GL["PHONG_WIN"])), draw_tri(),
        op("ShadeCullFront", b(0), e(GL["FLAT"])), op("ShadeCullFront", b(2), e(GL["CW"])),
        enable(GL["CULL_FACE"]), op("ShadeCullFront", b(1), e(GL["FRONT_AND_BACK"])), draw_tri(),
        op("GetLightMaterial", b(0), e(GL["LIGHT0"]), e(GL["POSITION"])),
        op("GetLightMaterial", b(3), e(GL["FRONT"]), e(GL["SHININESS"])),
        op("GetLightMaterial", b(1), e(GL["LIGHT1"]), e(GL["SPOT_DIRECTION"])))

gl_seed("fragment_state_fog_clip", 0x00,
        enable(GL["DEPTH_TEST"]), op("FragmentFuncs", b(0), e(GL["LEQUAL"])),
        op("DepthRangeClearValues", b(0), rd(1), rd(0)), op("DepthRangeClearValues", b(1), rd(2)),
        clear(GL["COLOR_BUFFER_BIT"] | GL["DEPTH_BUFFER_BIT"]), draw_tri(),
        enable(GL["BLEND"]),
        op("FragmentFuncs", b(4), e(GL["SRC_ALPHA"]), e(GL["ONE_MINUS_SRC_ALPHA"])),
        op("BlendColorEquation", b(0), e(GL["MAX"])),
        op("BlendColorEquation", b(1), rs(0.5, 0.5, 0.5, 2)),
        op("FragmentFuncs", b(3), e(GL["GREATER"]), r(0.5)), enable(GL["ALPHA_TEST"]),
        op("FragmentFuncs", b(2), b(1, 0, 1, 1)),
        op("ViewportScissor", b(0), i32(4), i32(4), i32(10), i32(10)), enable(GL["SCISSOR_TEST"]),
        op("ViewportScissor", b(1), i32(-100), i32(-100), i32(100000), i32(100000)), draw_tri(),
        op("ViewportScissor", b(1), i32(0), i32(0), i32(-1), i32(5)),
        op("ViewportScissor", b(0), i32(-(2**31)), i32(0), i32(2**31 - 1), i32(1)),
        clear(GL["COLOR_BUFFER_BIT"]), enable(GL["FOG"]),
        op("Fog", b(1), e(GL["FOG_MODE"]), i32(GL["LINEAR"])),
        op("Fog", b(0), e(GL["FOG_START"]), r(0.1)), op("Fog", b(0), e(GL["FOG_END"]), r(0.1)),
        op("Fog", b(2), e(GL["FOG_COLOR"]), b(0), rs(0.5, 0.5, 1, 1)),
        op("Fog", b(0), e(GL["FOG_DENSITY"]), r(-1)),
        op("ClipPlane", b(1), e(GL["CLIP_PLANE0"]), rd(1), rd(0), rd(0), rd(0.2),
           e(GL["CLIP_PLANE0"])), enable(GL["CLIP_PLANE0"]),
        op("PolygonModeOffset", b(0), r(1), r(1)), enable(GL["POLYGON_OFFSET_FILL"]), draw_tri(),
        op("DrawReadBuffer", b(1), e(GL["NONE"])), draw_tri(),
        op("DrawReadBuffer", b(1), e(GL["BACK"])), op("DrawReadBuffer", b(0), e(GL["NONE"])),
        read_pixels(0, 0, 8, 8, GL["RGBA"], GL["UNSIGNED_BYTE"]),
        op("DrawReadBuffer", b(1), e(0x0407)), op("Hint", e(GL["PERSPECTIVE_CORRECTION_HINT"]),
                                                   e(GL["NICEST"])))

tri_floats = [-0.8, -0.8, 0, 0.8, -0.6, 0, 0, 0.9, 0, -0.9, 0.5, 0.3, 0.9, 0.9, -0.3, 0.1, -0.9, 0]
gl_seed("client_arrays", 0x00,
        fill_floats(0, tri_floats), fill_bytes(512, [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255,
                                                     255] * 2),
        op("ArrayPointer", b(0), b(1), e(GL["FLOAT"]), stride(0), array_pointer_arena(0)),
        op("ClientState", b(1), e(GL["VERTEX_ARRAY"])),
        op("ArrayPointer", b(2), b(2), e(GL["UNSIGNED_BYTE"]), stride(0), array_pointer_arena(512)),
        op("ClientState", b(1), e(GL["COLOR_ARRAY"])),
        op("DrawArrays", e(GL["TRIANGLES"]), b(0), count(6)),
        op("DrawElements", b(4), e(GL["TRIANGLES"]), e(GL["UNSIGNED_BYTE"]), count(6), i32(0),
           i32(5), b(0, 1, 2, 3, 4, 5)),
        op("DrawElements", b(5), e(GL["TRIANGLE_STRIP"]), e(GL["UNSIGNED_SHORT"]), count(4),
           i32(0), i32(5), b(5, 4, 3, 2)),
        op("DrawElements", b(5), e(GL["TRIANGLES"]), e(GL["UNSIGNED_INT"]), count(3), i32(9),
           i32(2), b(0, 1, 2)),
        op("Begin", e(GL["TRIANGLES"])), op("ArrayElement", b(1, 0)), op("ArrayElement", b(1, 1)),
        op("ArrayElement", b(1, 2)), op("End"),
        op("ArrayPointer", b(1), b(0), e(GL["FLOAT"]), stride(12), array_pointer_arena(0)),
        op("ClientState", b(1), e(GL["NORMAL_ARRAY"])),
        op("ArrayPointer", b(3), b(1), e(GL["SHORT"]), stride(4), array_pointer_arena(100)),
        op("ClientState", b(1), e(GL["TEXTURE_COORD_ARRAY"])),
        op("DrawArrays", e(GL["LINE_STRIP"]), b(2, 1), count(5)),
        op("ArrayPointer", b(0), b(5), e(GL["FLOAT"]), stride(0), array_pointer_arena(0)),
        op("ArrayPointer", b(0), b(1), e(0x1234), stride(0), array_pointer_arena(0)),
        op("ArrayPointer", b(0), b(1), e(GL["FLOAT"]), b(3) + i32(-4), array_pointer_arena(0)),
        op("InterleavedArrays", e(GL["C4F_N3F_V3F"]), stride(0), array_pointer_arena(0)),
        op("DrawArrays", e(GL["TRIANGLES"]), b(0), count(3)),
        op("InterleavedArrays", e(GL["T2F_C4UB_V3F"]), stride(40), array_pointer_arena(8)),
        op("DrawArrays", e(GL["POINTS"]), b(0), count(40)),
        op("DrawArrays", e(GL["TRIANGLES"]), b(3) + i32(-1), count(3)),
        op("DrawArrays", e(12), b(0), count(3)),
        op("ClientState", b(0), e(GL["VERTEX_ARRAY"])), op("ClientState", b(1), e(0x8077)),
        op("DrawArrays", e(GL["TRIANGLES"]), b(0), count(3)))

gl_seed("buffer_objects", 0x00,
        fill_floats(0, tri_floats),
        op("GenDeleteBuffers", b(0), b(2)),
        op("BindBuffer", e(GL["ARRAY_BUFFER"]), buffer_name(1)),
        op("BufferData", e(GL["ARRAY_BUFFER"]), b(4) + struct.pack("<H", 4096), b(1),
           e(GL["STATIC_DRAW"])),
        op("ArrayPointer", b(0), b(1), e(GL["FLOAT"]), stride(12), array_pointer_offset(0)),
        op("ClientState", b(1), e(GL["VERTEX_ARRAY"])),
        op("DrawArrays", e(GL["TRIANGLES"]), b(0), count(6)),
        op("DrawArrays", e(GL["TRIANGLES"]), b(0), count(1000)),
        op("DrawArrays", e(GL["POINTS"]), b(3) + i32(2**31 - 2), count(3)),
        op("BindBuffer", e(GL["ELEMENT_ARRAY_BUFFER"]), buffer_name(2)),
        op("BufferData", e(GL["ELEMENT_ARRAY_BUFFER"]), b(0, 64), b(1), e(GL["DYNAMIC_DRAW"])),
        op("FillArena", b(0), struct.pack("<H", 0), b(5), bytes([0, 1, 2, 3, 4, 5])),
        op("BufferSubData", b(0), e(GL["ELEMENT_ARRAY_BUFFER"]), b(0, 0), b(0, 6)),
        op("DrawElements", b(0), e(GL["TRIANGLES"]), e(GL["UNSIGNED_BYTE"]), count(6), i32(0),
           i32(0), b(0)),
        op("DrawElements", b(0), e(GL["TRIANGLES"]), e(GL["UNSIGNED_INT"]), count(60), i32(0),
           i32(0), b(10)),
        op("DrawElements", b(2), e(GL["TRIANGLES"]), e(GL["UNSIGNED_SHORT"]), count(3), i32(0),
           i32(0), struct.pack("<Q", 2**63 + 5)),
        op("BufferSubData", b(0), e(GL["ELEMENT_ARRAY_BUFFER"]), b(3) + struct.pack("<Q", 2**62),
           b(0, 16)),
        op("BufferSubData", b(1), e(GL["ARRAY_BUFFER"]), b(2) + struct.pack("<H", 4000), b(0, 200)),
        op("BufferSubData", b(1), e(GL["ARRAY_BUFFER"]), b(0, 16), b(0, 64)),
        op("MapBuffer", b(0), e(GL["ARRAY_BUFFER"]), e(GL["READ_WRITE"]), bytes(range(64))),
        op("DrawArrays", e(GL["TRIANGLES"]), b(0), count(3)),
        op("BufferData", e(GL["ARRAY_BUFFER"]), b(0, 16), b(0), e(GL["STATIC_DRAW"])),
        op("BufferQuery", b(1), e(GL["ARRAY_BUFFER"]), e(GL["BUFFER_MAPPED"]), buffer_name(1)),
        op("MapBuffer", b(1), e(GL["ARRAY_BUFFER"])), op("MapBuffer", b(1), e(GL["ARRAY_BUFFER"])),
        op("BufferQuery", b(0), e(GL["ARRAY_BUFFER"]), e(GL["BUFFER_SIZE"])),
        op("BufferData", e(GL["ARRAY_BUFFER"]), b(6, 1), b(0), e(GL["STATIC_DRAW"])),
        op("BufferData", e(GL["ARRAY_BUFFER"]), b(0, 8), b(0), e(0)),
        op("BindBuffer", e(0x88EB), buffer_name(3)),
        op("GenDeleteBuffers", b(1), b(1), buffer_name(1)),
        op("DrawArrays", e(GL["TRIANGLES"]), b(0), count(3)),
        op("GenDeleteBuffers", b(0), b(7 + 8)), op("GenDeleteBuffers", b(2), buffer_name(2)))

gl_seed("display_lists", 0x00,
        op("NewList", list_name(1), e(GL["COMPILE"])), draw_tri(),
        op("Transform", b(0), rd(0), rd(0.1), rd(0.1), rd(0)), op("EndList"),
        op("NewList", list_name(2), e(GL["COMPILE_AND_EXECUTE"])), op("CallList", list_name(1)),
        op("CallList", list_name(1)), op("EndList"), op("CallList", list_name(2)),
        op("NewList", list_name(3), e(GL["COMPILE"])), op("CallList", list_name(3)),
        draw_tri("LINE_LOOP"), op("EndList"), op("CallList", list_name(3)),
        op("CallLists", b(3), e(GL["UNSIGNED_BYTE"]), b(1, 2, 3) + b(0) * 9),
        op("ListMisc", b(3), list_name(1)),
        op("CallLists", b(2), e(GL["UNSIGNED_SHORT"]), b(0, 1)),
        op("NewList", list_name(4), e(GL["COMPILE"])), op("Begin", e(GL["TRIANGLES"])),
        op("EndList"), op("CallList", list_name(4)), vertex3f(0, 0, 0), op("End"),
        op("NewList", list_name(5), e(GL["COMPILE"])),
        op("NewList", list_name(6), e(GL["COMPILE"])), op("EndList"), op("EndList"),
        op("NewList", b(0), e(GL["COMPILE"])), op("NewList", list_name(7), e(0x1302)),
        op("ListMisc", b(0), b(1) + struct.pack("<H", 10)), op("ListMisc", b(2), list_name(8)),
        op("ListMisc", b(1), list_name(1), b(1, 2)), op("CallList", list_name(2)),
        op("ListMisc", b(1), list_name(1), b(0) + i32(-1)))

gl_seed("attrib_stacks", 0x00,
        op("PushPopAttrib", b(1 + 2 * 16), e(GL["ALL_ATTRIB_BITS"])), enable(GL["LIGHTING"]),
        op("ViewportScissor", b(1), i32(1), i32(2), i32(3), i32(4)),
        op("PushPopAttrib", b(0 + 2 * 17), e(0)),
        op("PushPopAttrib", b(1), e(GL["ENABLE_BIT"] | GL["COLOR_BUFFER_BIT"])),
        enable(GL["BLEND"]), op("PushPopAttrib", b(0), e(0)),
        op("PushPopClientAttrib", b(1 + 2 * 16), e(GL["CLIENT_ALL_ATTRIB_BITS"])),
        op("PixelStore", b(1), e(GL["PACK_ALIGNMENT"]), i32(1)),
        op("ArrayPointer", b(0), b(1), e(GL["FLOAT"]), stride(0), array_pointer_arena(0)),
        op("ClientState", b(1), e(GL["VERTEX_ARRAY"])),
        op("PushPopClientAttrib", b(0 + 2 * 17), e(0)),
        op("NewList", list_name(1), e(GL["COMPILE"])), op("PushPopAttrib", b(1), e(0x000FFFFF)),
        op("ShadeCullFront", b(0), e(GL["FLAT"])), op("PushPopAttrib", b(0), e(0)),
        op("EndList"), op("CallList", list_name(1)), draw_tri())

gl_seed("read_pixels_pack_state", 0x00, draw_tri(),
        op("PixelStore", b(1), e(GL["PACK_ALIGNMENT"]), i32(8)),
        op("PixelStore", b(1), e(GL["PACK_ROW_LENGTH"]), b(40 + 2)),
        op("PixelStore", b(1), e(GL["PACK_SKIP_ROWS"]), b(5 + 2)),
        op("PixelStore", b(0), e(GL["PACK_SKIP_PIXELS"]), b(3 + 2)),
        op("PixelStore", b(1), e(GL["PACK_SWAP_BYTES"]), i32(1)),
        read_pixels(-5, -5, 40, 40, GL["RGBA"], GL["FLOAT"]),
        read_pixels(0, 0, 32, 32, GL["DEPTH_COMPONENT"], GL["UNSIGNED_INT"]),
        read_pixels(30, 30, 10, 10, GL["LUMINANCE_ALPHA"], GL["SHORT"]),
        read_pixels(-(2**31), 5, 7, 7, GL["BGRA"], GL["UNSIGNED_BYTE"]),
        read_pixels(0, 0, 3, 3, 0x1901, GL["UNSIGNED_BYTE"]),
        op("PixelStore", b(1), e(GL["PACK_ALIGNMENT"]), i32(3)),
        op("PixelStore", b(1), e(GL["PACK_ROW_LENGTH"]), b(0)),
        read_pixels(1, 1, 31, 31, GL["RGB"], GL["UNSIGNED_BYTE"]),
        op("ReadPixels", i32(0), i32(0), b(7, 0), b(4), e(GL["RGBA"]), e(GL["UNSIGNED_BYTE"])))

gl_seed("queries", 0x00, draw_tri(),
        *[op("GetState", b(k), e(GL[n])) for k, n in enumerate(
            ["MODELVIEW_MATRIX", "VIEWPORT", "CURRENT_COLOR", "LIST_INDEX", "DEPTH_RANGE",
             "ARRAY_BUFFER_BINDING", "LINE_WIDTH", "TEXTURE_2D"])],
        op("GetState", b(1), e(0xFFFF)), op("GetMisc", b(0), e(GL["VERTEX_ARRAY_POINTER"])),
        op("GetMisc", b(1), e(GL["VERSION"])), op("GetMisc", b(1), e(GL["EXTENSIONS"])),
        op("GetMisc", b(1), e(0)), op("GetMisc", b(2), e(GL["CLIP_PLANE0"] + 9)),
        op("IsEnabled", b(0), e(GL["DEPTH_TEST"])), op("IsEnabled", b(1), e(GL["VERTEX_ARRAY"])),
        op("GetError", b(3)))

gl_seed("osmesa_contexts", 0x00, draw_tri(),
        # slot 1: OSMesaCreateContextExt(BGRA, 16, 0, 0), bound to a 20x10 buffer
        op("CreateContext", b(1 + 4 * 1), e(GL["OSMESA_BGRA"]), b(2, 0, 0)),
        op("MakeCurrent", b(1 + 2), b(19, 9)), draw_tri(),
        op("OsMesaPixelStore", b(0), b(40 + 2)), op("OsMesaPixelStore", b(1), i32(0)), draw_tri(),
        op("OsMesaQueries", b(0 + 16), e(GL["OSMESA_WIDTH"])), op("OsMesaQueries", b(1 + 16)),
        op("OsMesaQueries", b(2 + 16)), op("OsMesaQueries", b(2)), op("OsMesaQueries", b(3)),
        op("OsMesaQueries", b(4), b(0)), op("OsMesaQueries", b(4 + 32), b"glNoSuchThing\0\0\0"),
        op("MakeCurrent", b(0), b(31, 31)), draw_tri(), op("MakeCurrent", b(0x40), b(0, 0)),
        draw_tri(), read_pixels(0, 0, 4, 4, GL["RGBA"], GL["UNSIGNED_BYTE"]),
        op("OsMesaQueries", b(2 + 8)), op("MakeCurrent", b(1 + 4), b(31, 31)),
        op("DestroyContext", b(1)), draw_tri(),
        # slot 0 again: OSMesaCreateContextAttribs({FORMAT, RGB, DEPTH_BITS, 0, PROFILE, core})
        op("CreateContext", b(0 + 4 * 2), e(0), b(3), e(0x22), b(0), e(GL["OSMESA_RGB"]),
           e(GL["OSMESA_DEPTH_BITS"]), b(2), b(0, 0), e(GL["OSMESA_PROFILE"]), b(1)),
        op("CreateContext", b(0 + 4 * 2), e(0), b(2), e(0x22), b(0), e(GL["OSMESA_RGB"]),
           e(GL["OSMESA_DEPTH_BITS"]), b(2), b(0, 0)),
        op("MakeCurrent", b(0), b(15, 15)), draw_tri(),
        read_pixels(0, 0, 16, 16, GL["DEPTH_COMPONENT"], GL["FLOAT"]),
        op("MakeCurrent", b(0x20), e(GL["FLOAT"]), b(15, 15)),
        op("MakeCurrent", b(0), b(7, 0)), op("MakeCurrent", b(0x18), b(15, 15)),
        op("CreateContext", b(1 + 2), e(GL["OSMESA_RGBA"])), op("DestroyContext", b(0)))

gl_seed("no_current_context", 0x00, op("MakeCurrent", b(0x40), b(0, 0)), draw_tri(),
        op("GenDeleteBuffers", b(0), b(2)), op("BindBuffer", e(GL["ARRAY_BUFFER"]), buffer_name(1)),
        op("BufferData", e(GL["ARRAY_BUFFER"]), b(0, 64), b(1), e(GL["STATIC_DRAW"])),
        op("NewList", list_name(1), e(GL["COMPILE"])), op("CallList", list_name(1)),
        op("ArrayPointer", b(0), b(1), e(GL["FLOAT"]), stride(0), array_pointer_arena(0)),
        op("ClientState", b(1), e(GL["VERTEX_ARRAY"])),
        op("DrawArrays", e(GL["TRIANGLES"]), b(0), count(3)),
        read_pixels(0, 0, 8, 8, GL["RGBA"], GL["UNSIGNED_BYTE"]),
        op("GetState", b(1), e(GL["VIEWPORT"])), op("GetMisc", b(1), e(GL["VERSION"])),
        op("OsMesaPixelStore", b(0), b(34)), op("OsMesaQueries", b(0), e(GL["OSMESA_WIDTH"])),
        op("MakeCurrent", b(0), b(31, 31)), draw_tri())

gl_seed("errors_inside_begin_end", 0x00, op("Begin", e(GL["TRIANGLES"])), vertex3f(0, 0, 0),
        op("MatrixMode", e(GL["PROJECTION"])), enable(GL["LIGHTING"]),
        op("DrawArrays", e(GL["TRIANGLES"]), b(0), count(3)), op("GenDeleteBuffers", b(0), b(1)),
        op("NewList", list_name(1), e(GL["COMPILE"])),
        read_pixels(0, 0, 4, 4, GL["RGBA"], GL["UNSIGNED_BYTE"]),
        op("GetState", b(1), e(GL["VIEWPORT"])), op("GetError", b(1)),
        op("Material", b(0), e(GL["FRONT"]), e(GL["SHININESS"]), r(10)),
        op("Begin", e(GL["POINTS"])), vertex3f(0.5, 0.5, 0), vertex3f(-0.5, 0.5, 0),
        op("PushPopAttrib", b(1), e(GL["ALL_ATTRIB_BITS"])), op("End"), op("End"),
        op("GetError", b(2)))

gl_seed("rgb_context_top_down_unaligned", 0x03 | 0x08 | 0x10, draw_tri(),
        op("OsMesaPixelStore", b(0), b(64 + 2)), draw_tri("QUADS", tri() + [(-0.9, 0.9, 0)]),
        read_pixels(0, 0, 32, 32, GL["RGB"], GL["UNSIGNED_BYTE"]), op("FinishFlush", b(0)),
        op("OsMesaQueries", b(1)))

gl_seed("bgra_context_without_depth", 0x02 | 0x04, enable(GL["DEPTH_TEST"]),
        clear(GL["COLOR_BUFFER_BIT"] | GL["DEPTH_BUFFER_BIT"]), draw_tri(),
        read_pixels(0, 0, 8, 8, GL["DEPTH_COMPONENT"], GL["FLOAT"]), op("OsMesaQueries", b(2)),
        read_pixels(0, 0, 8, 8, GL["BGRA"], GL["UNSIGNED_BYTE"]))

gl_seed("huge_and_special_values", 0x00,
        op("Begin", e(GL["TRIANGLES"])),
        burst([(float("nan"), 0, 0), (1e38, 1e38, 0), (float("inf"), -1e38, 0),
               (-0.5, -0.5, 0), (0.5, -0.5, 0), (0, 3e9, 0)]), op("End"),
        op("ViewportScissor", b(1), i32(2**31 - 1), i32(-(2**31)), i32(2**31 - 1), i32(2**31 - 1)),
        draw_tri(), op("ViewportScissor", b(1), i32(-40000), i32(0), i32(16384), i32(16384)),
        draw_tri(), op("ViewportScissor", b(1), i32(0), i32(0), i32(32), i32(32)),
        op("LineWidthPointSize", b(0), r(16777216.0)), draw_tri("POINTS"),
        op("LineWidthPointSize", b(1), r(1000.0)), draw_tri("LINES"),
        op("DepthRangeClearValues", b(0), rd(float("nan")), rd(float("-inf"))), draw_tri(),
        op("DepthRangeClearValues", b(2), rs(float("nan"), 1e38, -1, float("inf"))),
        clear(0xFFFFFFFF), clear(GL["COLOR_BUFFER_BIT"]),
        op("Color", b(0 + 4 * 7), i32(-1), i32(2**31 - 1), i32(0), i32(5)),
        op("Color", b(3 + 4 * 4), rd(float("nan")), rd(1e300), rd(-1e300), rd(0)),
        op("Normal", b(1 + 2 * 0), i32(127), i32(-128), i32(0)), op("TexCoord", b(7 + 8 * 3),
                                                                      rd(1), rd(2), rd(3), rd(4)),
        op("Rect", b(1 + 2 * 3), rd(-1e300), rd(-1e300), rd(1e300), rd(1e300)),
        op("Rect", b(2 * 1), i32(-(2**31)), i32(0), i32(2**31 - 1), i32(1)))
