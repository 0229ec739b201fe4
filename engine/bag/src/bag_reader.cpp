#include "superion/bag/bag_reader.h"

#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "sqlite.h"
#include "superion/bag/metadata.h"

namespace superion::bag {
namespace {

constexpr std::uint64_t kMaxMessageBytes = 1ULL << 30;

bool has_table(sql::Database& db, const std::string& name) {
  sql::Statement st;
  if (!st.prepare(db, "SELECT 1 FROM sqlite_master WHERE type='table' AND name=?")) return false;
  st.bind(1, name);
  return st.step() == SQLITE_ROW;
}

bool has_column(sql::Database& db, const std::string& table, const std::string& column) {
  sql::Statement st;
  if (!st.prepare(db, "SELECT 1 FROM pragma_table_info('" + table + "') WHERE name=?")) return false;
  st.bind(1, column);
  return st.step() == SQLITE_ROW;
}

// .db3 files of a folder in their split order (name_0, name_1, ... by the trailing number).
std::vector<std::string> db3_files(const std::filesystem::path& folder) {
  std::vector<std::pair<long, std::string>> found;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    if (e.path().extension() != ".db3") continue;
    const std::string stem = e.path().stem().string();
    const auto us = stem.rfind('_');
    const long n = us == std::string::npos ? 0 : std::strtol(stem.c_str() + us + 1, nullptr, 10);
    found.emplace_back(n, e.path().filename().string());
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

}  // namespace

struct BagReader::Impl {
  struct File {
    std::string path;
    sql::Database db;
    std::map<std::int64_t, std::string> topic_names;  // this file's topic ids
    bool has_source_timestamp = false;
    std::int64_t start_ns = 0, end_ns = 0;
  };
  std::filesystem::path folder;
  std::vector<File> files;
  std::map<std::string, std::string> definitions;
  bool compressed = false;
  std::size_t current = 0;
  sql::Statement cursor;
  bool cursor_open = false;
  std::int64_t seek_ns = 0;

  Status open_cursor() {
    File& f = files[current];
    const std::string cols = f.has_source_timestamp ? "topic_id, timestamp, data, source_timestamp"
                                                     : "topic_id, timestamp, data, 0";
    if (Status s = cursor.prepare(f.db, "SELECT " + cols + " FROM messages WHERE timestamp >= ? ORDER BY timestamp, id");
        !s) {
      return s;
    }
    cursor.bind(1, seek_ns);
    cursor_open = true;
    return Status::ok();
  }
};

BagReader::BagReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BagReader::~BagReader() = default;

Result<std::unique_ptr<BagReader>> BagReader::open(const std::filesystem::path& folder) {
  using R = Result<std::unique_ptr<BagReader>>;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return R::error(folder.string() + ": not a bag folder");
  auto impl = std::make_unique<Impl>();
  impl->folder = folder;
  std::vector<std::string> warnings;

  // metadata.yaml: read when present, for the compression mode and a cross-check.
  std::optional<BagSummary> meta;
  const auto meta_path = folder / "metadata.yaml";
  if (std::filesystem::exists(meta_path, ec)) {
    std::ifstream in(meta_path);
    std::stringstream text;
    text << in.rdbuf();
    auto parsed = parse_metadata_yaml(text.str());
    if (parsed) {
      meta = parsed.value();
    } else {
      warnings.push_back(parsed.error() + "; the summary is rebuilt from the .db3 files");
    }
  } else {
    warnings.push_back("metadata.yaml is missing (the recorder did not finish?); the summary is rebuilt from the .db3 files");
  }
  if (meta && meta->storage_identifier != "sqlite3") {
    return R::error(meta_path.string() + ": storage '" + meta->storage_identifier + "' is not sqlite3");
  }
  if (meta && !meta->compression_mode.empty() &&
      (meta->compression_mode != "MESSAGE" || meta->compression_format != "zstd")) {
    return R::error(meta_path.string() + ": compression " + meta->compression_format + "/" + meta->compression_mode +
                    " is not supported (only zstd per message)");
  }
  impl->compressed = meta && meta->compression_mode == "MESSAGE";

  const auto names = db3_files(folder);
  if (names.empty()) return R::error(folder.string() + ": no .db3 file");
  BagSummary summary;
  summary.compression_format = meta ? meta->compression_format : "";
  summary.compression_mode = meta ? meta->compression_mode : "";
  std::map<std::string, TopicSummary> topics;
  for (const auto& name : names) {
    Impl::File f;
    f.path = name;
    const auto path = (folder / name).string();
    // Read-write when allowed: sqlite recovers a WAL left by a killed recorder.
    const int flags = access(path.c_str(), W_OK) == 0 ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY;
    if (Status s = f.db.open(path, flags); !s) return s;
    if (!has_table(f.db, "messages") || !has_table(f.db, "topics")) {
      // has_table also fails on a file that is not sqlite at all: say which.
      sql::Statement probe;
      if (Status s = probe.prepare(f.db, "SELECT count(*) FROM sqlite_master"); !s || probe.step() != SQLITE_ROW) {
        return R::error(path + ": not an SQLite database (truncated or foreign file)");
      }
      return R::error(path + ": not a rosbag2 sqlite3 file (no 'messages' or 'topics' table)");
    }
    f.has_source_timestamp = has_column(f.db, "messages", "source_timestamp");
    sql::Statement st;
    if (Status s = st.prepare(f.db, "SELECT id, name, type, serialization_format, offered_qos_profiles FROM topics"); !s) {
      return s;
    }
    while (st.step() == SQLITE_ROW) {
      const std::string topic = st.text(1);
      f.topic_names[st.int64(0)] = topic;
      auto& t = topics[topic];
      t.info.name = topic;
      t.info.type = st.text(2);
      t.info.serialization_format = st.text(3);
      t.info.qos = parse_qos_profiles_yaml(st.text(4));
    }
    if (has_table(f.db, "message_definitions")) {
      sql::Statement d;
      if (d.prepare(f.db, "SELECT topic_type, encoding, encoded_message_definition FROM message_definitions")) {
        while (d.step() == SQLITE_ROW) {
          if (d.text(1) == "ros2msg") impl->definitions[d.text(0)] = d.text(2);
        }
      }
    }
    sql::Statement counts;
    if (Status s = counts.prepare(f.db, "SELECT topic_id, count(*), sum(length(data)), min(timestamp), max(timestamp)"
                                        " FROM messages GROUP BY topic_id");
        !s) {
      return s;
    }
    FileSummary fs{name, 0, 0, 0};
    std::int64_t lo = 0, hi = 0;
    int rc = 0;
    while ((rc = counts.step()) == SQLITE_ROW) {
      const auto it = f.topic_names.find(counts.int64(0));
      if (it == f.topic_names.end()) {
        warnings.push_back(path + ": messages of an unknown topic id " + std::to_string(counts.int64(0)) + " are skipped");
        continue;
      }
      auto& t = topics[it->second];
      t.message_count += static_cast<std::uint64_t>(counts.int64(1));
      t.bytes += static_cast<std::uint64_t>(counts.int64(2));
      lo = fs.message_count == 0 ? counts.int64(3) : std::min(lo, counts.int64(3));
      hi = fs.message_count == 0 ? counts.int64(4) : std::max(hi, counts.int64(4));
      fs.message_count += static_cast<std::uint64_t>(counts.int64(1));
    }
    if (rc != SQLITE_DONE) return f.db.error("counting messages (the file may be damaged)");
    // Receive times are ns since the epoch: a negative one is damage, and refusing it keeps
    // hi - lo and start + duration below are within int64.
    if (fs.message_count > 0 && lo < 0) return Status::error(path + ": messages with a negative timestamp (the file is damaged)");
    fs.starting_time_ns = lo;
    fs.duration_ns = hi - lo;
    f.start_ns = lo;
    f.end_ns = hi;
    if (fs.message_count > 0) {
      const std::int64_t end = summary.message_count == 0 ? hi : std::max(summary.starting_time_ns + summary.duration_ns, hi);
      summary.starting_time_ns = summary.message_count == 0 ? lo : std::min(summary.starting_time_ns, lo);
      summary.duration_ns = end - summary.starting_time_ns;
    }
    summary.message_count += fs.message_count;
    summary.files.push_back(fs);
    impl->files.push_back(std::move(f));
  }
  for (auto& [name, t] : topics) summary.topics.push_back(t);
  if (meta && meta->message_count != summary.message_count) {
    warnings.push_back("metadata.yaml counts " + std::to_string(meta->message_count) + " messages, the .db3 files hold " +
                       std::to_string(summary.message_count) + " (recording interrupted?); using the .db3 files");
  }
  std::unique_ptr<BagReader> reader{new BagReader(std::move(impl))};
  reader->summary_ = std::move(summary);
  reader->warnings_ = std::move(warnings);
  return reader;
}

std::optional<std::string> BagReader::definition(const std::string& ros_type) const {
  const auto it = impl_->definitions.find(ros_type);
  if (it == impl_->definitions.end()) return std::nullopt;
  return it->second;
}

Result<bool> BagReader::next(BagMessage& out) {
  auto& im = *impl_;
  while (im.current < im.files.size()) {
    if (!im.cursor_open) {
      if (Status s = im.open_cursor(); !s) return s;
    }
    const int rc = im.cursor.step();
    if (rc == SQLITE_ROW) {
      auto& f = im.files[im.current];
      const auto topic = f.topic_names.find(im.cursor.int64(0));
      if (topic == f.topic_names.end()) continue;
      out.topic = topic->second;
      out.receive_timestamp_ns = im.cursor.int64(1);
      out.source_timestamp_ns = im.cursor.int64(3);
      const auto blob = im.cursor.blob(2);
      if (!im.compressed) {
        out.data.assign(blob.begin(), blob.end());
        return true;
      }
      const unsigned long long size = ZSTD_getFrameContentSize(blob.data(), blob.size());
      if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN || size > kMaxMessageBytes) {
        return Result<bool>::error(f.path + ": a message of " + out.topic + " is not a valid zstd frame");
      }
      out.data.resize(size);
      const std::size_t n = ZSTD_decompress(out.data.data(), out.data.size(), blob.data(), blob.size());
      if (ZSTD_isError(n) != 0 || n != size) {
        return Result<bool>::error(f.path + ": a message of " + out.topic + " does not decompress");
      }
      return true;
    }
    if (rc != SQLITE_DONE) {
      Status s = im.files[im.current].db.error("reading messages");
      im.cursor_open = false;
      ++im.current;  // go on with the next file
      return s;
    }
    im.cursor_open = false;
    ++im.current;
  }
  return false;
}

Status BagReader::seek(std::int64_t t_ns) {
  auto& im = *impl_;
  im.seek_ns = t_ns;
  im.cursor_open = false;
  im.current = 0;
  // Skip the files that end before t.
  while (im.current + 1 < im.files.size() && im.files[im.current].end_ns < t_ns) ++im.current;
  return Status::ok();
}

}  // namespace superion::bag
