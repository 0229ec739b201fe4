#pragma once
// The model library: a folder of targets, each a YAML metadata file naming its geometry (a PLY
// mesh sampled to points, or a PCD/PLY point cloud). The YAML is strict: an unknown key, a missing
// required key or a bad value is an error naming it.
//
//   id: amphora                      # required, unique in the library
//   name: Amphora lying on its side
//   file: amphora.ply                # required, relative to the YAML file
//   diameter_m: 0.51                 # required: largest extent, checked against the points
//   symmetry: revolution             # none | revolution | discrete (default none)
//   symmetry_axis: [1, 0, 0]         # model frame, through the origin
//   symmetry_order: 2                # discrete only
//   up_axis: [0, 0, 1]               # optional: model axis pointing up when resting
//   surface: closed                  # closed | view (default closed)
//   sample_spacing_m: 0.005          # meshes only (default 0.005)
//   T_model_grasp: [16 numbers, row-major]

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "superion/common/result.h"
#include "superion/recognition/model.h"

namespace superion::recognition {

// A mesh is refused when area / sample_spacing_m² exceeds this: 5 m² at the default 5 mm. The
// project's targets have 0.26–0.39 m², 10 000–16 000 samples. (It bounds the time of loading a
// model too: its k-d tree over 1.9 million points took over 10 s in the fuzzing build.)
inline constexpr std::size_t kMaxSurfaceSamples = 200'000;

struct ModelMetadata {
  ModelInfo info;
  std::filesystem::path file;  // as written (relative to the YAML's folder)
};

// Parses metadata text; `source` names the file in error messages.
[[nodiscard]] Result<ModelMetadata> parse_model_metadata(const std::string& yaml_text, const std::string& source);
[[nodiscard]] std::string model_metadata_yaml(const ModelInfo& info, const std::string& file);

// A model from a metadata YAML, or straight from a .pcd/.ply file: then the id is the file's stem,
// a mesh is a closed surface and a point cloud a view.
[[nodiscard]] Result<TargetModel> load_model(const std::filesystem::path& path);

class ModelLibrary {
 public:
  // Every *.yaml in the folder; one bad model fails the whole library, naming it.
  static Result<ModelLibrary> load(const std::filesystem::path& directory);

  [[nodiscard]] std::shared_ptr<const TargetModel> find(const std::string& id) const;
  [[nodiscard]] std::vector<std::string> ids() const;
  [[nodiscard]] std::size_t size() const { return models_.size(); }

 private:
  std::vector<std::shared_ptr<const TargetModel>> models_;
};

// SUPERION_MODELS_DIR when set, else the source tree's models/ folder.
[[nodiscard]] std::filesystem::path default_models_dir();

// Isometries as 16 numbers, row-major (last row 0 0 0 1, orthonormal rotation).
[[nodiscard]] Result<Eigen::Isometry3d> isometry_from_row_major(const std::vector<double>& values);
[[nodiscard]] std::vector<double> row_major(const Eigen::Isometry3d& T);

}  // namespace superion::recognition
