# One static library per pipeline stage, in pipeline order (see docs/ARCHITECTURE.md).
add_subdirectory(core)       # shared value types: vertices, varyings, fixed point
add_subdirectory(textbook)   # the course's algorithms exactly as taught (clipping, lines, fill)
add_subdirectory(shade)      # lighting equation, fragment shading
add_subdirectory(texture)    # texture sampling, filters, level of detail, environments
add_subdirectory(vertex)     # transforms, normal matrix, per-vertex lighting
add_subdirectory(assembly)   # primitive assembly, provoking vertex
add_subdirectory(clip)       # outcodes, homogeneous clipping
add_subdirectory(cull)       # facing, glCullFace
add_subdirectory(output)     # framebuffer, masks, PNG
add_subdirectory(picture)    # text (FreeType) and labelled grids of framebuffers
add_subdirectory(depth)      # z-buffer tests
add_subdirectory(raster)     # triangles (half-space), lines (diamond exit), points
add_subdirectory(pipeline)   # one draw call through every stage
add_subdirectory(scene)      # mesh import, normals, camera, built-in scene
add_subdirectory(render)     # modeling: a scene turned into draw calls

# The whole library, as users link it.
add_library(softgl INTERFACE)
target_link_libraries(softgl INTERFACE softgl_pipeline softgl_scene softgl_render)
add_subdirectory(gl)         # OpenGL 1.x + OSMesa C interface (libsoftgl_osmesa)
