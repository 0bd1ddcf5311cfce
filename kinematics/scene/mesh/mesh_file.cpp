#include "kinematics/scene/mesh/mesh_file.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kinviz {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// A COLLADA file's <asset> conversion to metres, Z up: the <unit meter="..."> (1 when absent)
// and the rotation of its <up_axis> (Y_UP when absent, as COLLADA says) onto Z.
aiMatrix4x4 colladaToMetresZUp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t begin = text.find("<asset");
  const std::size_t end = text.find("</asset>", begin == std::string::npos ? 0 : begin);
  ai_real meter = 1;
  std::string up = "Y_UP";
  if (begin != std::string::npos && end != std::string::npos) {
    const std::string asset = text.substr(begin, end - begin);
    const std::size_t unit = asset.find("<unit");
    if (unit != std::string::npos) {
      const std::size_t close = asset.find('>', unit);
      const std::size_t attr = asset.find("meter=", unit);
      if (attr != std::string::npos && attr < close) {
        const char* start = asset.c_str() + attr + 7;  // past meter=" (or ')
        char* stop = nullptr;
        const double v = std::strtod(start, &stop);
        if (stop != start && v > 0.0 && std::isfinite(v)) meter = ai_real(v);
      }
    }
    const std::size_t axis = asset.find("<up_axis>");
    if (axis != std::string::npos) {
      const std::size_t stop = asset.find("</up_axis>", axis);
      std::string value = asset.substr(axis + 9, stop == std::string::npos ? 0 : stop - axis - 9);
      value.erase(std::remove_if(value.begin(), value.end(),
                                 [](unsigned char c) { return std::isspace(c); }),
                  value.end());
      up = value;
    }
  }
  aiMatrix4x4 r;  // identity: Z_UP
  if (up == "Y_UP") {
    r = aiMatrix4x4(1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1);  // y -> z, z -> -y
  } else if (up == "X_UP") {
    r = aiMatrix4x4(0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1);  // x -> z, z -> -x
  }
  aiMatrix4x4 s;
  s.a1 = s.b2 = s.c3 = meter;
  return r * s;
}

// The meshes of `node` placed by `t` (file -> metres, Z up), and those of its children.
// Throws MeshError past kMaxMeshTriangles (a mesh placed by many nodes counts each time).
void addNode(const std::string& path, const aiScene& scene, const aiNode& node,
             const aiMatrix4x4& t, MeshSurface& out) {
  const bool mirrored = t.Determinant() < 0;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const auto base = std::uint32_t(out.positions.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = t * mesh.mVertices[v];
      out.positions.emplace_back(float(p.x), float(p.y), float(p.z));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      std::array<std::uint32_t, 3> tri{base + face.mIndices[0], base + face.mIndices[1],
                                       base + face.mIndices[2]};
      if (mirrored) std::swap(tri[1], tri[2]);
      out.triangles.push_back(tri);
    }
    if (out.triangles.size() > kMaxMeshTriangles)
      throw MeshError(path, "the mesh's nodes place more than " +
                                std::to_string(kMaxMeshTriangles) +
                                " triangles (see docs/limits.md)");
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    addNode(path, scene, *node.mChildren[c], t * node.mChildren[c]->mTransformation, out);
}

}  // namespace

MeshSurface readMeshFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw MeshError(path, "no such mesh file");
  if (!fs::is_regular_file(status)) throw MeshError(path, "the mesh file is not a regular file");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (ec) throw MeshError(path, "cannot read the mesh file: " + ec.message());
  if (bytes > kMaxMeshFileBytes)
    throw MeshError(path, "the mesh file has " + std::to_string(bytes) + " bytes, more than " +
                              std::to_string(kMaxMeshFileBytes >> 20) +
                              " MiB (see docs/limits.md)");
  const std::string ext = lowerExtension(path);
  if (ext != ".stl" && ext != ".obj" && ext != ".dae")
    throw MeshError(path, "unknown mesh format '" + ext + "', expected .stl, .obj or .dae");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw MeshError(path, "cannot read the mesh file (permission?)");
  }
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "not a mesh file";
    throw MeshError(path, "cannot read the mesh: " + why);
  }
  std::size_t faces = 0;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) faces += scene->mMeshes[k]->mNumFaces;
  if (faces > kMaxMeshTriangles)
    throw MeshError(path, "the mesh has " + std::to_string(faces) + " triangles, more than " +
                              std::to_string(kMaxMeshTriangles) + " (see docs/limits.md)");
  MeshSurface out;
  // A COLLADA root's transform is assimp's own take on the unit and up axis: kinviz's instead.
  aiMatrix4x4 root = scene->mRootNode->mTransformation;
  if (ext == ".dae") root = colladaToMetresZUp(path);
  addNode(path, *scene, *scene->mRootNode, root, out);
  if (out.triangles.empty()) throw MeshError(path, "the mesh file holds no triangle");
  return out;
}

}  // namespace kinviz
