#pragma once
// Internal: GL declarations (libOSMesa exports the whole GL API; no loader needed) and small RAII helpers.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <string>
#include <vector>

namespace render::detail {

// Compiles and links a program from vertex, optional geometry, and fragment sources.
// Throws std::runtime_error with the GL info log on failure.
GLuint build_program(const char* vertex_src, const char* geometry_src, const char* fragment_src);

// One interleaved vertex: position (relative to the renderer's origin), normal, colour.
struct Vertex {
  float position[3];
  float normal[3];
  float colour[4];
  float under_water = 0.0f;  // 1: a corner of a static triangle below the still-water plane (its water tint)
};

// A vertex array with its buffers. Triangles (indexed) or lines (a vertex list for GL_LINES / GL_LINE_STRIP).
struct GpuMesh {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ebo = 0;
  GLsizei index_count = 0;  // triangles: indices; lines: vertices

  void upload(const std::vector<Vertex>& vertices, const std::vector<GLuint>& indices, GLenum usage);
  void release();
};

}  // namespace render::detail
