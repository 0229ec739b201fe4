#pragma once
// Helpers shared by the fuzz targets (one LLVMFuzzerTestOneInput per target, tests/fuzz/*_fuzz.cpp).
// A target must never crash, leak, hang or allocate without bound on any input; an error value or
// a documented exception (std::exception from a config parser) is the right answer to bad input.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <unistd.h>

namespace superion::fuzz {

inline std::span<const std::uint8_t> bytes(const std::uint8_t* data, std::size_t size) { return {data, size}; }
inline std::string text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A fresh folder of this process (one per process: libFuzzer runs inputs one after another).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::filesystem::path p = std::filesystem::path(base != nullptr && *base != '\0' ? base : "/tmp") /
                              ("superion-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch_dir(), ec);
    });
    return p;
  }();
  return dir;
}

inline void write_file(const std::filesystem::path& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// Little-endian reads from a byte cursor; zero past the end (the fuzzer shortens inputs freely).
struct Cursor {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t pos = 0;
  std::uint8_t u8() { return pos < size ? data[pos++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8)); }
  std::uint32_t u32() { return u16() | (std::uint32_t{u16()} << 16); }
  [[nodiscard]] std::size_t left() const { return size - pos; }
  [[nodiscard]] const std::uint8_t* here() const { return data + pos; }
};

// A failed property (not a crash of the code under test, but a wrong answer): abort, so that
// libFuzzer keeps the input and the replay test fails.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz property failed: %s\n", what);
    std::abort();
  }
}

}  // namespace superion::fuzz
