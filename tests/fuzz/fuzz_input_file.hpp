#pragma once
// The fuzz input written to a file, for the loaders that only take a path. One file per process (the
// name carries the pid), overwritten on every input, in /dev/shm when it exists so that no disk is hit.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace seatpan::fuzz {

inline std::string write_input_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::filesystem::path dir = std::filesystem::is_directory("/dev/shm")
                                               ? std::filesystem::path("/dev/shm")
                                               : std::filesystem::temp_directory_path();
  const std::string path = (dir / ("seatpan-fuzz-" + std::to_string(::getpid()) + "-" + name)).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness, not the parser, failed: stop loudly
  return path;
}

}  // namespace seatpan::fuzz
