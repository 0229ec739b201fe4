// The ordinary-test driver of a fuzz target: feeds every file of the folders (or files) named on
// the command line to LLVMFuzzerTestOneInput, once, in name order. Built with the normal compiler
// and no libFuzzer, so the regular suite (ctest) replays the seed corpus and every input a fuzzer
// once crashed on (tests/fuzz/regressions/<target>/). Fails when a named folder is missing.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <vector>

// The allocation limit of a fuzz run (-rss_limit_mb=2048, which libFuzzer also applies to a
// single malloc): a replayed input that once asked for more (a "memory bomb") must fail here too.
constexpr std::size_t kMaxAllocationBytes = std::size_t{2048} << 20;

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SUPERION_REPLAY_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SUPERION_REPLAY_ASAN 1
#endif

#ifdef SUPERION_REPLAY_ASAN
// Under AddressSanitizer its allocator enforces the limit (the environment may still override).
extern "C" const char* __asan_default_options() {  // NOLINT(bugprone-reserved-identifier)
  return "max_allocation_size_mb=2048:allocator_may_return_null=0";
}
#else
// Without it, operator new does (the allocations of the decoders are all operator new).
namespace {
void* checked_allocation(std::size_t size) {
  if (size > kMaxAllocationBytes) {
    std::fprintf(stderr, "replay: allocation of %zu bytes exceeds the fuzzing limit of %zu\n", size,
                 kMaxAllocationBytes);
    std::abort();
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t size) { return checked_allocation(size); }
void* operator new[](std::size_t size) { return checked_allocation(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg = argv[i];
    if (std::filesystem::is_directory(arg)) {
      for (const auto& e : std::filesystem::directory_iterator(arg)) {
        if (e.is_regular_file() && e.path().filename() != ".gitkeep") files.push_back(e.path());
      }
    } else if (std::filesystem::is_regular_file(arg)) {
      files.push_back(arg);
    } else {
      std::fprintf(stderr, "replay: %s does not exist\n", argv[i]);
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> raw{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::fprintf(stderr, "replay: %s (%zu bytes)\n", f.c_str(), raw.size());
    // A copy of exactly the file's size, so that a read past its end is one past the allocation.
    std::vector<std::uint8_t> input(raw.begin(), raw.end());
    static std::uint8_t no_bytes = 0;  // libFuzzer never passes a null pointer, not even for size 0
    LLVMFuzzerTestOneInput(input.empty() ? &no_bytes : input.data(), input.size());
  }
  std::printf("replay: %zu inputs, no crash\n", files.size());
  return 0;
}
