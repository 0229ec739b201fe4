#include "superion/recognition/model_library.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include "superion/recognition/cloud_io.h"
#include "superion/recognition/ply_io.h"
#include "yaml_fields.h"

#ifndef SUPERION_MODELS_DIR
#define SUPERION_MODELS_DIR "models"
#endif

namespace superion::recognition {

namespace {

constexpr std::uint64_t kSamplingSeed = 1;

const char* symmetry_name(SymmetryType t) {
  switch (t) {
    case SymmetryType::none: return "none";
    case SymmetryType::revolution: return "revolution";
    case SymmetryType::discrete: return "discrete";
  }
  return "none";
}

// Values as written: float noise (1e-16 for a zero, 0.144000006 for 0.144) rounded off.
double clean(double v) { return std::round(v * 1e9) / 1e9 + 0.0; }

std::string vector_text(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os << "[" << clean(v.x()) << ", " << clean(v.y()) << ", " << clean(v.z()) << "]";
  return os.str();
}

Result<std::string> read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<std::string>::error("cannot open " + path.string());
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Geometry of a model file: a mesh with faces is sampled; vertices alone are points.
Result<TargetModel> model_from_geometry(ModelInfo info, const std::filesystem::path& file, bool surface_from_file) {
  const std::string ext = file.extension().string();
  if (ext == ".ply" || ext == ".PLY") {
    Result<Mesh> mesh = read_ply(file);
    if (!mesh) return Result<TargetModel>::error(mesh.error());
    if (!mesh.value().triangles.empty()) {
      if (surface_from_file) info.surface = ModelSurface::closed;
      // Refused before sampling: a large surface at a fine spacing would ask for more points than
      // memory holds (and a k-d tree over them takes minutes), from a file of a few bytes.
      const double area = surface_area(mesh.value());
      const double expected = area / (info.sample_spacing_m * info.sample_spacing_m);
      if (!(expected <= double(kMaxSurfaceSamples))) {
        std::ostringstream why;
        why << file.string() << ": the mesh's surface, " << area << " m², sampled every " << info.sample_spacing_m
            << " m would give about " << std::llround(std::min(expected, 1e18)) << " points, more than the "
            << kMaxSurfaceSamples << " a model may have (raise sample_spacing_m, or check the mesh's units)";
        return Result<TargetModel>::error(why.str());
      }
      SurfaceSamples samples = sample_surface(mesh.value(), info.sample_spacing_m, kSamplingSeed);
      return TargetModel::create(std::move(info), std::move(samples.points), std::move(samples.normals),
                                 std::move(mesh).value());
    }
    if (surface_from_file) info.surface = ModelSurface::view;
    return TargetModel::create(std::move(info), std::move(mesh.value().vertices));
  }
  Result<std::shared_ptr<InputCloud>> cloud = load_cloud(file);
  if (!cloud) return Result<TargetModel>::error(cloud.error());
  if (surface_from_file) info.surface = ModelSurface::view;
  return TargetModel::create(std::move(info), cloud_points(*cloud.value()));
}

}  // namespace

Result<Eigen::Isometry3d> isometry_from_row_major(const std::vector<double>& v) {
  if (v.size() != 16) return Result<Eigen::Isometry3d>::error("expected 16 numbers, got " + std::to_string(v.size()));
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) M(r, c) = v[static_cast<std::size_t>(4 * r + c)];
  }
  if (!M.allFinite()) return Result<Eigen::Isometry3d>::error("the matrix has non-finite entries");
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-6) {
    return Result<Eigen::Isometry3d>::error("the last row must be 0 0 0 1");
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3 || R.determinant() < 0.0) {
    return Result<Eigen::Isometry3d>::error("the rotation part is not a rotation matrix");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  T.translation() = M.topRightCorner<3, 1>();
  return T;
}

std::vector<double> row_major(const Eigen::Isometry3d& T) {
  std::vector<double> v(16);
  const Eigen::Matrix4d M = T.matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) v[static_cast<std::size_t>(4 * r + c)] = M(r, c);
  }
  return v;
}

Result<ModelMetadata> parse_model_metadata(const std::string& yaml_text, const std::string& source) {
  using R = Result<ModelMetadata>;
  ModelMetadata meta;
  std::set<std::string> seen;
  try {
    const YAML::Node root = YAML::Load(yaml_text);
    const auto number = [&](double& out) {
      return [&out, &seen](const YAML::Node& n, const std::string& key) {
        out = detail::yaml_number(n, key);
        seen.insert(key);
      };
    };
    detail::read_yaml_map(
        root, "",
        {{"id", [&](const YAML::Node& n, const std::string& k) { meta.info.id = detail::yaml_string(n, k); seen.insert(k); }},
         {"name", [&](const YAML::Node& n, const std::string& k) { meta.info.name = detail::yaml_string(n, k); }},
         {"file", [&](const YAML::Node& n, const std::string& k) { meta.file = detail::yaml_string(n, k); seen.insert(k); }},
         {"diameter_m", number(meta.info.diameter_m)},
         {"sample_spacing_m", number(meta.info.sample_spacing_m)},
         {"symmetry",
          [&](const YAML::Node& n, const std::string& k) {
            const std::string s = detail::yaml_string(n, k);
            if (s == "none") meta.info.symmetry.type = SymmetryType::none;
            else if (s == "revolution") meta.info.symmetry.type = SymmetryType::revolution;
            else if (s == "discrete") meta.info.symmetry.type = SymmetryType::discrete;
            else throw detail::YamlError(k + ": '" + s + "' is not one of none, revolution, discrete");
          }},
         {"symmetry_axis",
          [&](const YAML::Node& n, const std::string& k) {
            const auto v = detail::yaml_numbers(n, k, 3);
            meta.info.symmetry.axis = Eigen::Vector3d(v[0], v[1], v[2]);
          }},
         {"symmetry_order",
          [&](const YAML::Node& n, const std::string& k) {
            const long long order = detail::yaml_integer(n, k);
            if (order < 1 || order > 360) throw detail::YamlError(k + " = " + std::to_string(order) + " is out of range [1, 360]");
            meta.info.symmetry.order = static_cast<int>(order);
          }},
         {"up_axis",
          [&](const YAML::Node& n, const std::string& k) {
            const auto v = detail::yaml_numbers(n, k, 3);
            meta.info.up_axis = Eigen::Vector3d(v[0], v[1], v[2]);
          }},
         {"surface",
          [&](const YAML::Node& n, const std::string& k) {
            const std::string s = detail::yaml_string(n, k);
            if (s == "closed") meta.info.surface = ModelSurface::closed;
            else if (s == "view") meta.info.surface = ModelSurface::view;
            else throw detail::YamlError(k + ": '" + s + "' is not one of closed, view");
          }},
         {"T_model_grasp", [&](const YAML::Node& n, const std::string& k) {
            const auto T = isometry_from_row_major(detail::yaml_numbers(n, k, 16));
            if (!T) throw detail::YamlError(k + ": " + T.error());
            meta.info.T_model_grasp = T.value();
          }}});
  } catch (const YAML::Exception& e) {
    return R::error(source + ": YAML does not parse: " + e.what());
  } catch (const detail::YamlError& e) {
    return R::error(source + ": " + e.what());
  }
  for (const char* required : {"id", "file", "diameter_m"}) {
    if (seen.count(required) == 0) return R::error(source + ": the required key '" + std::string(required) + "' is missing");
  }
  if (meta.info.id.empty()) return R::error(source + ": id is empty");
  if (!(meta.info.diameter_m > 0.0 && meta.info.diameter_m < 100.0)) {
    return R::error(source + ": diameter_m = " + std::to_string(meta.info.diameter_m) + " is out of range (0, 100)");
  }
  if (!(meta.info.sample_spacing_m > 1e-4 && meta.info.sample_spacing_m <= 0.1)) {
    return R::error(source + ": sample_spacing_m = " + std::to_string(meta.info.sample_spacing_m) +
                    " is out of range [0.0001, 0.1]");
  }
  if (meta.info.symmetry.type == SymmetryType::discrete && meta.info.symmetry.order < 2) {
    return R::error(source + ": symmetry 'discrete' needs symmetry_order >= 2");
  }
  if (meta.info.name.empty()) meta.info.name = meta.info.id;
  return meta;
}

std::string model_metadata_yaml(const ModelInfo& info, const std::string& file) {
  std::ostringstream os;
  os << std::setprecision(9);
  os << "id: " << info.id << "\n";
  os << "name: " << info.name << "\n";
  os << "file: " << file << "\n";
  os << "diameter_m: " << info.diameter_m << "\n";
  os << "symmetry: " << symmetry_name(info.symmetry.type) << "\n";
  if (info.symmetry.type != SymmetryType::none) os << "symmetry_axis: " << vector_text(info.symmetry.axis) << "\n";
  if (info.symmetry.type == SymmetryType::discrete) os << "symmetry_order: " << info.symmetry.order << "\n";
  if (info.up_axis) os << "up_axis: " << vector_text(*info.up_axis) << "\n";
  os << "surface: " << (info.surface == ModelSurface::closed ? "closed" : "view") << "\n";
  os << "sample_spacing_m: " << info.sample_spacing_m << "\n";
  os << "T_model_grasp: [";
  const auto v = row_major(info.T_model_grasp);
  for (std::size_t i = 0; i < v.size(); ++i) os << (i == 0 ? "" : (i % 4 == 0 ? ",\n                " : ", ")) << clean(v[i]);
  os << "]\n";
  return os.str();
}

Result<TargetModel> load_model(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    Result<std::string> text = read_text(path);
    if (!text) return Result<TargetModel>::error(text.error());
    Result<ModelMetadata> meta = parse_model_metadata(text.value(), path.string());
    if (!meta) return Result<TargetModel>::error(meta.error());
    const std::filesystem::path file = path.parent_path() / meta.value().file;
    Result<TargetModel> model = model_from_geometry(meta.value().info, file, false);
    if (!model) return Result<TargetModel>::error(path.string() + ": " + model.error());
    return model;
  }
  ModelInfo info;
  info.id = path.stem().string();
  info.name = info.id;
  return model_from_geometry(info, path, true);
}

Result<ModelLibrary> ModelLibrary::load(const std::filesystem::path& directory) {
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec)) {
    return Result<ModelLibrary>::error("model library " + directory.string() + " is not a folder");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ModelLibrary library;
  std::set<std::string> ids;
  for (const auto& f : files) {
    Result<TargetModel> model = load_model(f);
    if (!model) return Result<ModelLibrary>::error(model.error());
    if (!ids.insert(model.value().id()).second) {
      return Result<ModelLibrary>::error(f.string() + ": id '" + model.value().id() + "' is used twice");
    }
    library.models_.push_back(std::make_shared<const TargetModel>(std::move(model).value()));
  }
  if (library.models_.empty()) return Result<ModelLibrary>::error("model library " + directory.string() + " holds no *.yaml");
  return library;
}

std::shared_ptr<const TargetModel> ModelLibrary::find(const std::string& id) const {
  for (const auto& m : models_) {
    if (m->id() == id) return m;
  }
  return nullptr;
}

std::vector<std::string> ModelLibrary::ids() const {
  std::vector<std::string> out;
  for (const auto& m : models_) out.push_back(m->id());
  return out;
}

std::filesystem::path default_models_dir() {
  if (const char* env = std::getenv("SUPERION_MODELS_DIR"); env != nullptr && *env != '\0') return env;
  return SUPERION_MODELS_DIR;
}

}  // namespace superion::recognition
