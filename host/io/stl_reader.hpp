// STL reader: binary or ASCII triangle surfaces into one indexed triangle list.
//
// Binary is recognised by its size (84 + 50 n bytes, n the count after the 80-byte header), so a
// binary file whose header starts with "solid" is still read as binary; anything else must be
// ASCII ("solid ... facet normal ... outer loop vertex x y z x3 endloop endfacet ... endsolid",
// keywords in any case, CRLF or LF line ends, several solids in one file). Vertices with equal
// coordinates (exactly; -0 equals +0) become one vertex, numbered in order of first appearance.
// Normals in the file are ignored: orientation comes from the vertex order.
//
// Refused with one InputError line naming the file (and the line, for ASCII): not an STL, a
// binary count that does not match the file size (truncated, or absurd: checked before anything
// is allocated), no triangles, NaN or infinite vertex coordinates, more triangles than int32
// ids can index.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hexsmooth {

struct IndexedTriangles {
  std::vector<double> vertices;  // x, y, z per vertex
  std::vector<int> triangles;    // three vertex ids per triangle, in the file's order
  std::string origin;            // the file, for messages about the surface

  int vertex_count() const { return static_cast<int>(vertices.size() / 3); }
  int triangle_count() const { return static_cast<int>(triangles.size() / 3); }
};

IndexedTriangles read_stl(const std::string& path);

// The same from the file's bytes; `origin` names it in messages.
IndexedTriangles parse_stl(const std::string& bytes, const std::string& origin);

}  // namespace hexsmooth
