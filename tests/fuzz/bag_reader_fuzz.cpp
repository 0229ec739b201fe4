// Reading a bag (engine/bag BagReader, what superion-replay, superion-bag and the recorder's
// tests use) from a folder made of the input (bag_input.h: metadata.yaml and one .db3), then every
// message's CDR decoded as its topic's type (from_cdr), as `superion-bag export` does.
#include <filesystem>
#include <map>

#include "bag_input.h"
#include "fuzz_support.h"
#include "superion/bag/bag_reader.h"
#include "superion/bag/names.h"
#include "superion/transport/cdr.h"
#include "superion/transport/type_names.h"
#include "wire_types.h"

using namespace superion;

namespace {

// ROS type ("sensor_msgs/msg/Image") -> index into fuzz::WireTypes.
const std::map<std::string, std::size_t>& wire_type_index() {
  static const std::map<std::string, std::size_t> index = [] {
    std::map<std::string, std::size_t> m;
    for (std::size_t i = 0; i < fuzz::kWireTypeCount; ++i) {
      fuzz::with_wire_type(i, [&]<class T>() {
        if (auto ros = bag::ros_type_from_dds(std::string{transport::type_name<T>()})) m[*ros] = i;
      });
    }
    return m;
  }();
  return index;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Cursor in{data, size};
  const std::size_t n = std::min<std::size_t>(in.u32(), in.left());
  const std::filesystem::path folder = fuzz::scratch_dir() / "bag";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  if (n > 0) fuzz::write_file(folder / "metadata.yaml", in.here(), n);
  in.pos += n;
  fuzz::write_file(folder / "bag_0.db3", in.here(), in.left());

  auto reader = bag::BagReader::open(folder);
  if (!reader) return 0;
  bag::BagReader& r = *reader.value();
  std::map<std::string, std::size_t> topic_type;
  for (const auto& t : r.summary().topics) {
    (void)r.definition(t.info.type);
    if (auto it = wire_type_index().find(t.info.type); it != wire_type_index().end()) {
      topic_type[t.info.name] = it->second;
    }
  }
  bag::BagMessage m;
  for (int k = 0; k < 2000; ++k) {  // errors are values and reading goes on past them: bound it
    auto more = r.next(m);
    if (more && !more.value()) break;
    if (!more) continue;
    if (auto it = topic_type.find(m.topic); it != topic_type.end()) {
      fuzz::with_wire_type(it->second, [&]<class T>() { (void)transport::from_cdr<T>(m.data); });
    }
  }
  (void)r.seek(r.summary().starting_time_ns);
  if (auto more = r.next(m); more && more.value()) (void)m.data.size();
  return 0;
}
