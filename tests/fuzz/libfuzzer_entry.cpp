// The libFuzzer entry point of one fuzz target (fuzz_targets.hpp), chosen at compile time by
// KINVIZ_FUZZ_TARGET (Scene, Expression, Png or Generated): built four times by the optional
// KINVIZ_LIBFUZZER build with clang (tests/fuzz/libfuzzer.cmake, docs/testing.md). A finding
// (an outcome the target does not accept) aborts, so libFuzzer keeps the input as a crash.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/fuzz/fuzz_targets.hpp"

#ifndef KINVIZ_FUZZ_TARGET
#error "KINVIZ_FUZZ_TARGET must name a target: Scene, Expression, Png or Generated"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace kinviz::fuzz;
  const Outcome o =
      runTarget(Target::KINVIZ_FUZZ_TARGET, std::string(reinterpret_cast<const char*>(data), size));
  if (!o.ok) {
    std::fprintf(stderr, "kinviz %s fuzz finding: %s\n", targetName(Target::KINVIZ_FUZZ_TARGET),
                 o.problem.c_str());
    std::abort();
  }
  return 0;
}
