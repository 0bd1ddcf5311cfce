#pragma once
// Where a URDF's mesh file is (docs/urdf.md, "Meshes"), as ROS finds it: "package://NAME/REST"
// in the package NAME found in the search paths (the --package-path folders in order, then those
// of ROS_PACKAGE_PATH): a folder that is NAME itself, or holds a folder NAME, or whose
// package.xml names NAME, searched to a bounded depth; "file://PATH" and a plain path as written,
// relative to the URDF file's folder.

#include <optional>
#include <string>
#include <vector>

namespace kinviz {

/// The folders searched for packages: `package_paths` (--package-path) in order, then the
/// entries of ROS_PACKAGE_PATH.
std::vector<std::string> packageSearchPaths(const std::vector<std::string>& package_paths);

/// The result of resolving a mesh's file name.
struct ResolvedMeshPath {
  std::optional<std::string> path;  ///< the file, when it exists
  std::vector<std::string> tried;   ///< the places looked in, for the message when it does not
};

/// Resolves the <mesh filename=...> `uri` of the URDF file `urdf_path` through `search_paths`.
ResolvedMeshPath resolveMeshPath(const std::string& uri, const std::string& urdf_path,
                                 const std::vector<std::string>& search_paths);

}  // namespace kinviz
