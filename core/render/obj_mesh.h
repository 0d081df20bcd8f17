#pragma once
// Wavefront OBJ text to a TriangleMesh, through tinyobjloader. Separate from
// shape_builder so the reader can be fed from memory (the fuzz target
// tests/fuzz/obj_mesh_fuzzer.cpp does).
//
// Errors are InputErrors: a malformed number names the OBJ file and line;
// a file tinyobjloader rejects, an index out of range or a mesh with no
// triangles names `where` (the scene line that asked for the mesh).

#include <filesystem>
#include <string>

#include "core/render/triangle_mesh.h"
#include "core/scene/params/source_location.h"

namespace phosphor {

// `file` names the text in messages.
TriangleMesh parseObjMesh(const std::string& text, const std::string& file, const SourceLocation& where);

// Reads `file`; a missing or unreadable file is an error at `where`.
TriangleMesh readObjMesh(const std::filesystem::path& file, const SourceLocation& where);

}  // namespace phosphor
