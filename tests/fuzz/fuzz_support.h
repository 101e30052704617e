#pragma once
// Shared by the libFuzzer targets (tools/fuzz). A target feeds the fuzzer's bytes to one reader
// and checks the contract every reader of user input has (README, "Bad input"):
//  - it returns a value or throws a std::exception whose message names the input's file;
//  - it never crashes, hangs, leaks or invokes undefined behaviour (the sanitizers check that);
//  - what it returns is well formed (finite numbers, unit rotations: the target checks).
// A broken contract aborts with one line naming the property, which libFuzzer reports as a crash
// and saves the input as crash-<sha1>. Every such input becomes a unit test (tests/fuzz/README.md).
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <unistd.h>

namespace regolith::fuzz {

/// One fuzzing process's scratch file or folder: /tmp/regolith_fuzz_<pid>_<name>.
inline std::string ScratchPath(const std::string& name) {
  return "/tmp/regolith_fuzz_" + std::to_string(::getpid()) + "_" + name;
}

inline void WriteBytes(const std::string& path, const uint8_t* data, size_t size) {
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!os) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

[[noreturn]] inline void Broken(const std::string& property, const std::string& detail) {
  std::fprintf(stderr, "fuzz: contract broken: %s: %s\n", property.c_str(), detail.c_str());
  std::abort();
}

/// The error a reader threw must name the file it read (one clear line a user can act on).
inline void CheckNamesFile(const std::exception& e, const std::string& file) {
  const std::string what = e.what();
  if (what.find(file) == std::string::npos) Broken("the error names the file " + file, what);
  if (what.find('\n') != std::string::npos && what.find('\n') + 1 < what.size())
    Broken("the error is one line", what);
}

inline void CheckFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) Broken("a value read is finite", what + " = " + std::to_string(v));
}

/// A pose read from a file is finite and its rotation is a rotation.
inline void CheckPose(const Eigen::Isometry3d& T, const std::string& what) {
  for (int i = 0; i < 3; ++i) CheckFinite(T.translation()[i], what + " translation");
  const Eigen::Matrix3d R = T.linear();
  if (!R.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0.0)
    Broken("a rotation read is orthonormal", what);
}

/// A file reader with a quick form (sweep and hunt files): both forms of `data` read as `file`.
template <class Parse>
void ReadBothForms(const uint8_t* data, size_t size, const std::string& file, Parse parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (bool quick : {false, true}) {
    try {
      parse(text, file, quick);
    } catch (const std::exception& e) {
      CheckNamesFile(e, file);
    }
  }
}

/// Seeds a target makes itself (its input format needs a selector byte or a built file): when
/// the environment names REGOLITH_FUZZ_SEEDS=DIR, LLVMFuzzerInitialize writes them there with
/// WriteSeed and exits (tools/fuzz adds the shipped files to the corpus itself).
inline const char* SeedDirAsked() { return std::getenv("REGOLITH_FUZZ_SEEDS"); }
inline void WriteSeed(const std::string& dir, const std::string& name, int selector, const std::string& content) {
  std::string bytes;
  if (selector >= 0) bytes.push_back(static_cast<char>(selector));
  bytes += content;
  WriteBytes(dir + "/" + name, reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace regolith::fuzz
