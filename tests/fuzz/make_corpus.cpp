// superion-fuzz-make-corpus OUT_DIR [REPO_ROOT]: writes the seed corpus of every fuzz target into
// OUT_DIR/<target>/, each seed made by the project's own code (the encoders, writers and default
// configurations the decoders must read back), plus the project's configuration and model YAML
// files from REPO_ROOT. Run by scripts/fuzz.sh --make-corpus; the output is committed in
// tests/fuzz/corpus/ (small: a few KB per target).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "bag_input.h"
#include "image_input.h"
#include "superion/bag/bag_writer.h"
#include "superion/bag/names.h"
#include "superion/recognition/mesh_primitives.h"
#include "superion/recognition/model_library.h"
#include "superion/recognition/pcd_io.h"
#include "superion/recognition/ply_io.h"
#include "superion/recognition/recognizer_config.h"
#include "superion/transport/cdr.h"
#include "superion/transport/cloud_conversions.h"
#include "superion/transport/image_conversions.h"
#include "superion/transport/type_names.h"
#include "wire_types.h"

using namespace superion;
namespace fs = std::filesystem;

namespace {

using Bytes = std::vector<std::uint8_t>;

fs::path g_out;

void put(const std::string& target, const std::string& name, const Bytes& bytes) {
  const fs::path dir = g_out / target;
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}
void put(const std::string& target, const std::string& name, const std::string& text) {
  put(target, name, Bytes(text.begin(), text.end()));
}
Bytes read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
template <class T>
Bytes value_or_die(Result<T> r, const char* what) {
  if (!r) {
    std::fprintf(stderr, "make-corpus: %s: %s\n", what, r.status().message().c_str());
    std::exit(1);
  }
  if constexpr (std::is_same_v<T, Bytes>) {
    return r.value();
  } else {
    return {};
  }
}
template <class T>
T must(Result<T> r, const char* what) {
  if (!r) {
    std::fprintf(stderr, "make-corpus: %s: %s\n", what, r.status().message().c_str());
    std::exit(1);
  }
  return std::move(r.value());
}
Bytes with_last(Bytes b, std::uint8_t last) {
  b.push_back(last);
  return b;
}

msg::Header header() {
  msg::Header h;
  h.stamp = {1700000000, 250000000};
  h.frame_id = "camera";
  return h;
}

cv::Mat pattern(int rows, int cols, int type) {
  cv::Mat m(rows, cols, type);
  cv::randu(m, cv::Scalar::all(0), cv::Scalar::all(type == CV_32FC1 ? 1.0 : 250.0));
  return m;
}

void image_corpus() {
  int k = 0;
  const struct {
    const char* encoding;
    int type;
  } cases[] = {{"mono8", CV_8UC1}, {"bgr8", CV_8UC3}, {"rgb8", CV_8UC3},   {"bgra8", CV_8UC4}, {"rgba8", CV_8UC4},
               {"mono16", CV_16UC1}, {"16UC1", CV_16UC1}, {"32FC1", CV_32FC1}, {"8UC1", CV_8UC1},  {"8UC3", CV_8UC3},
               {"8UC4", CV_8UC4}};
  for (const auto& c : cases) {
    msg::Image image = must(transport::to_image_msg(pattern(4, 5, c.type), header(), c.encoding), c.encoding);
    put("image_msg", "le_" + std::string{c.encoding}, fuzz::image_input(image));
    // Big-endian: the same header with the flag set (the decoder swaps 16- and 32-bit samples).
    image.is_bigendian = 1;
    put("image_msg", "be_" + std::string{c.encoding}, fuzz::image_input(image));
    // Rows padded to a step that is not a multiple of the element size.
    msg::Image padded = image;
    padded.is_bigendian = 0;
    padded.step = image.step + 3;
    padded.data.assign(std::size_t{padded.step} * padded.height, 7);
    put("image_msg", "padded_" + std::string{c.encoding}, fuzz::image_input(padded));
    ++k;
  }
  msg::Image empty;
  empty.encoding = "bgr8";
  put("image_msg", "zero_size", fuzz::image_input(empty));
  msg::Image foreign = empty;
  foreign.encoding = "yuv422";
  foreign.width = 2;
  foreign.height = 1;
  foreign.step = 4;
  foreign.data.assign(4, 1);
  put("image_msg", "unsupported_encoding", fuzz::image_input(foreign));
  foreign.encoding = "nv21";  // not in the table: the raw-string form of the layout
  put("image_msg", "raw_encoding", fuzz::image_input(foreign));
}

void compressed_corpus() {
  const auto jpeg = [](const cv::Mat& m, int quality) {
    return must(transport::to_compressed_msg(m, header(), quality), "jpeg").data;
  };
  const auto png = [](const cv::Mat& m) {
    Bytes out;
    cv::imencode(".png", m, out);
    return out;
  };
  const auto seed = [](std::uint8_t format, const Bytes& data) {
    Bytes b{format};
    b.insert(b.end(), data.begin(), data.end());
    return b;
  };
  put("compressed_image", "jpeg_bgr", seed(0, jpeg(pattern(8, 12, CV_8UC3), 50)));
  put("compressed_image", "jpeg_mono", seed(4, jpeg(pattern(9, 7, CV_8UC1), 90)));
  put("compressed_image", "png_bgr", seed(1, png(pattern(6, 5, CV_8UC3))));
  put("compressed_image", "png_mono16", seed(3, png(pattern(4, 4, CV_16UC1))));
  put("compressed_image", "png_bgra", seed(1, png(pattern(3, 5, CV_8UC4))));
  put("compressed_image", "ros_format_jpeg", seed(2, jpeg(pattern(8, 8, CV_8UC3), 20)));
}

pcl::PointCloud<pcl::PointXYZ> xyz_cloud(std::uint32_t width, std::uint32_t height) {
  pcl::PointCloud<pcl::PointXYZ> c;
  c.width = width;
  c.height = height;
  c.resize(std::size_t{width} * height);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = {0.1F * i, -0.2F * i, 1.0F + 0.01F * i};
  if (height > 1) c[1].x = std::numeric_limits<float>::quiet_NaN();
  return c;
}

void cloud_corpus() {
  const auto cdr = [](const msg::PointCloud2& m) { return value_or_die(transport::to_cdr(m), "cloud cdr"); };
  put("cloud_msg", "xyz", cdr(transport::to_cloud_msg(xyz_cloud(5, 1), header())));
  put("cloud_msg", "xyz_organised", cdr(transport::to_cloud_msg(xyz_cloud(3, 2), header())));
  pcl::PointCloud<pcl::PointXYZRGB> rgb;
  rgb.resize(4);
  for (std::size_t i = 0; i < rgb.size(); ++i) {
    rgb[i].x = 1.0F * i;
    rgb[i].rgba = 0xFF102030U + i;
  }
  put("cloud_msg", "xyzrgb", cdr(transport::to_cloud_msg(rgb, header())));
  // A foreign layout: FLOAT64 x y z, a UINT32 rgba, big endian, packed to 28 bytes a point.
  msg::PointCloud2 m;
  m.header = header();
  m.width = 3;
  m.height = 1;
  m.fields = {{"x", 0, msg::PointField::kFloat64, 1},
              {"y", 8, msg::PointField::kFloat64, 1},
              {"z", 16, msg::PointField::kFloat64, 1},
              {"rgba", 24, msg::PointField::kUint32, 1}};
  m.is_bigendian = true;
  m.point_step = 28;
  m.row_step = 28 * 3 + 4;  // padded rows
  m.data.assign(std::size_t{m.row_step} * m.height, 0x3F);
  put("cloud_msg", "float64_bigendian_padded", cdr(m));
  msg::PointCloud2 empty;
  empty.header = header();
  put("cloud_msg", "empty", cdr(empty));
}

// One valid sample of every wire type (the order of fuzz::WireTypes).
template <class T>
T sample();
template <>
msg::Image sample() {
  return must(transport::to_image_msg(pattern(2, 3, CV_8UC3), header()), "image");
}
template <>
msg::CompressedImage sample() {
  return must(transport::to_compressed_msg(pattern(8, 8, CV_8UC1), header(), 30), "compressed");
}
template <>
msg::PointCloud2 sample() {
  return transport::to_cloud_msg(xyz_cloud(2, 1), header());
}
template <>
msg::Range sample() {
  msg::Range r;
  r.header = header();
  r.field_of_view = 0.1F;
  r.min_range = 0.2F;
  r.max_range = 30.0F;
  r.range = 4.5F;
  return r;
}
template <>
msg::PoseStamped sample() {
  msg::PoseStamped p;
  p.header = header();
  p.pose.position = {1, 2, -3};
  return p;
}
template <>
msg::TwistStamped sample() {
  msg::TwistStamped t;
  t.header = header();
  t.twist.linear = {0.1, 0, 0};
  return t;
}
template <>
msg::TrackState sample() {
  msg::TrackState s;
  s.header = header();
  s.mode = msg::TrackMode::track;
  s.corners = {{{10, 10}, {50, 10}, {50, 40}, {10, 40}}};
  s.image_width = 640;
  s.image_height = 480;
  return s;
}
template <>
msg::IbvsState sample() {
  msg::IbvsState s;
  s.header = header();
  s.engaged = true;
  return s;
}
template <>
msg::RecognitionState sample() {
  msg::RecognitionState s;
  s.header = header();
  s.model_id = "amphora";
  return s;
}
template <>
msg::OperatorCommand sample() {
  msg::OperatorCommand c;
  c.header = header();
  c.command_id = 7;
  c.issuer = "console";
  c.target_role = "auv";
  c.kind = msg::CommandKind::select_roi;
  c.roi = {10, 20, 100, 80};
  return c;
}
template <>
msg::CommandAck sample() {
  msg::CommandAck a;
  a.header = header();
  a.command_id = 7;
  a.issuer = "console";
  a.responder = "superion-engine";
  a.accepted = false;
  a.reason = "no target model";
  return a;
}
template <>
msg::VehicleNavigation sample() {
  msg::VehicleNavigation n;
  n.header = header();
  n.vehicle = "auv";
  n.altitude_m = 2.5F;
  return n;
}
template <>
msg::Heartbeat sample() {
  msg::Heartbeat h;
  h.header = header();
  h.process = "superion-engine";
  h.role = "auv";
  h.seq = 3;
  h.pipelines = {{"vision", 15.0F}, {"servo", 30.0F}};
  return h;
}
template <>
msg::BodyVelocityReq sample() {
  msg::BodyVelocityReq r;
  r.header = header();
  return r;
}

void cdr_corpus() {
  for (std::size_t i = 0; i < fuzz::kWireTypeCount; ++i) {
    fuzz::with_wire_type(i, [&]<class T>() {
      const Bytes cdr = value_or_die(transport::to_cdr(sample<T>()), "cdr");
      put("cdr", "type_" + std::to_string(i), with_last(cdr, static_cast<std::uint8_t>(i)));
    });
  }
  for (int kind = 0; kind <= static_cast<int>(msg::CommandKind::reject_grasp); ++kind) {
    msg::OperatorCommand c = sample<msg::OperatorCommand>();
    c.kind = static_cast<msg::CommandKind>(kind);
    c.model_id = kind == static_cast<int>(msg::CommandKind::select_model) ? "toolbox" : "";
    c.pose_seq = 4;
    put("operator_command", "command_" + std::to_string(kind),
        with_last(value_or_die(transport::to_cdr(c), "command"), 0));
  }
  put("operator_command", "ack",
      with_last(value_or_die(transport::to_cdr(sample<msg::CommandAck>()), "ack"), 1));
}

std::string ascii_pcd(bool organised) {
  return std::string{"# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"} +
         (organised ? "WIDTH 2\nHEIGHT 2\n" : "WIDTH 4\nHEIGHT 1\n") +
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n0.1 0.2 0.3 1\n1 2 3 4\nnan nan nan 0\n-1.5e-2 4 5 9\n";
}

// binary_compressed: fields stored one after the other (x x x.. y y y.. z z z..), LZF-compressed.
// Written with literal runs only (a valid LZF stream: control byte n < 32, then n + 1 bytes).
std::string compressed_pcd() {
  const std::vector<float> xyz = {0.1F, 0.2F, 0.3F, 1.0F, 2.0F, 3.0F, 4.0F, 5.0F, 6.0F};  // 3 points
  std::vector<std::uint8_t> soa;
  for (int field = 0; field < 3; ++field) {
    for (int p = 0; p < 3; ++p) {
      const float v = xyz[p * 3 + field];
      const auto* b = reinterpret_cast<const std::uint8_t*>(&v);
      soa.insert(soa.end(), b, b + 4);
    }
  }
  std::vector<std::uint8_t> lzf;
  for (std::size_t i = 0; i < soa.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, soa.size() - i);
    lzf.push_back(static_cast<std::uint8_t>(n - 1));
    lzf.insert(lzf.end(), soa.begin() + i, soa.begin() + i + n);
  }
  std::string out = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA binary_compressed\n";
  const auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(static_cast<std::uint32_t>(lzf.size()));
  u32(static_cast<std::uint32_t>(soa.size()));
  out.append(lzf.begin(), lzf.end());
  return out;
}

const char* kAsciiPly =
    "ply\nformat ascii 1.0\ncomment made by make_corpus\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";

void recognition_corpus(const fs::path& scratch) {
  recognition::PcdPoints points;
  points.width = 3;
  points.height = 2;
  points.points = {{0, 0, 1}, {0.1F, 0, 1}, {0.2F, 0, 1}, {0, 0.1F, 1}, {NAN, NAN, NAN}, {0.2F, 0.1F, 1}};
  const fs::path pcd = scratch / "binary.pcd";
  if (!recognition::write_pcd(pcd, points)) std::exit(1);
  const fs::path ply = scratch / "box.ply";
  if (!recognition::write_ply(ply, recognition::make_box({0.2, 0.1, 0.05}), "make_corpus")) std::exit(1);
  const Bytes pcd_bytes = read_file(pcd), ply_bytes = read_file(ply);
  put("pcd", "binary_organised.pcd", pcd_bytes);
  put("pcd", "ascii.pcd", ascii_pcd(false));
  put("pcd", "ascii_organised.pcd", ascii_pcd(true));
  put("pcd", "binary_compressed.pcd", compressed_pcd());
  put("ply", "box_binary.ply", ply_bytes);
  put("ply", "quad_ascii.ply", std::string{kAsciiPly});
  put("cloud_io", "cloud.pcd", with_last(pcd_bytes, 0));
  put("cloud_io", "cloud.ply", with_last(ply_bytes, 1));
  const std::string ascii = ascii_pcd(false);  // one string: begin and end of the same object
  put("cloud_io", "model.pcd", with_last(Bytes(ascii.begin(), ascii.end()), 2));
  put("cloud_io", "model.ply", with_last(Bytes(kAsciiPly, kAsciiPly + std::strlen(kAsciiPly)), 3));

  recognition::ModelInfo info;
  info.id = "box";
  info.name = "A box";
  info.diameter_m = 0.23;
  info.up_axis = Eigen::Vector3d::UnitZ();
  put("model_metadata", "box.yaml", recognition::model_metadata_yaml(info, "box.ply"));
  put("recognizer_config", "defaults.yaml", recognition::recognizer_config_yaml(recognition::RecognizerConfig{}));
}

void bag_corpus(const fs::path& scratch) {
  for (const bool compress : {false, true}) {
    const fs::path folder = scratch / (compress ? "bag_zstd" : "bag_plain");
    bag::BagWriterOptions options;
    options.compress = compress;
    auto writer = must(bag::BagWriter::create(folder, options), "bag");
    const auto topic = [&](const std::string& name, std::string_view dds_type) {
      bag::TopicInfo t;
      t.name = name;
      t.type = bag::ros_type_from_dds(std::string{dds_type}).value_or("");
      if (!writer->add_topic(t)) std::exit(1);
    };
    topic("/superion/operator/command", transport::type_name<msg::OperatorCommand>());
    topic("/superion/auv/track_state", transport::type_name<msg::TrackState>());
    topic("/superion/auv/camera/image", transport::type_name<msg::Image>());
    const auto write = [&](const std::string& name, std::int64_t t, const Bytes& data) {
      bag::BagMessage m;
      m.topic = name;
      m.receive_timestamp_ns = t;
      m.source_timestamp_ns = t - 1000;
      m.data = data;
      if (!writer->write(m)) std::exit(1);
    };
    const std::int64_t t0 = 1700000000'000000000;
    write("/superion/operator/command", t0, value_or_die(transport::to_cdr(sample<msg::OperatorCommand>()), "c"));
    write("/superion/auv/track_state", t0 + 1000000, value_or_die(transport::to_cdr(sample<msg::TrackState>()), "t"));
    write("/superion/auv/camera/image", t0 + 2000000, value_or_die(transport::to_cdr(sample<msg::Image>()), "i"));
    if (!writer->close()) std::exit(1);
    std::string metadata;
    for (const auto& e : fs::directory_iterator(folder)) {
      if (e.path().filename() == "metadata.yaml") {
        const Bytes b = read_file(e.path());
        metadata.assign(b.begin(), b.end());
      }
    }
    Bytes db3;
    for (const auto& e : fs::directory_iterator(folder)) {
      if (e.path().extension() == ".db3") db3 = read_file(e.path());
    }
    const std::string name = compress ? "zstd" : "plain";
    put("bag_reader", name + "_with_metadata", fuzz::bag_input(metadata, db3));
    put("bag_reader", name + "_db3_only", fuzz::bag_input("", db3));
    put("bag_metadata", name + "_metadata.yaml", metadata);
  }
}

void copy_repo_files(const fs::path& repo) {
  const auto copy = [&](const std::string& target, const fs::path& file) {
    if (fs::exists(file)) put(target, file.filename().string(), read_file(file));
  };
  copy("engine_config", repo / "config/sim.yaml");
  for (const char* s : {"default.yaml", "p_only.yaml", "sea_trial.yaml"}) copy("servo_config", repo / "engine/servo/scenarios" / s);
  for (const char* m : {"amphora.yaml", "toolbox.yaml", "waterwheel_bucket.yaml"}) copy("model_metadata", repo / "models" / m);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR [REPO_ROOT]\n", argv[0]);
    return 2;
  }
  g_out = argv[1];
  const fs::path scratch = fs::temp_directory_path() / ("superion-make-corpus-" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  image_corpus();
  compressed_corpus();
  cloud_corpus();
  cdr_corpus();
  recognition_corpus(scratch);
  bag_corpus(scratch);
  if (argc > 2) copy_repo_files(argv[2]);
  fs::remove_all(scratch);
  std::printf("make-corpus: wrote %s\n", g_out.c_str());
  return 0;
}
