#include "app/commands/compare_command.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "app/cli/args.hpp"
#include "app/cli/output_path.hpp"
#include "app/cli/short_path.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/image_compare.hpp"
#include "app/io/png.hpp"

namespace kinviz {

namespace {

constexpr const char* kUsageLine =
    "usage: kinviz compare EXPECTED.png ACTUAL.png [--metric rms|max|perceptual] [--tol X] "
    "[--diff OUT.png]";

struct BadUsage : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

double parseTolerance(const std::string& text) {
  const std::optional<double> v = parseDecimal(text);
  if (!v || *v < 0)
    throw BadUsage("option --tol: '" + text +
                   "' is not a non-negative decimal number, expected e.g. 0, 2 or 0.5");
  return *v;
}

}  // namespace

std::string compareUsage() {
  return std::string(kUsageLine) +
         "\n\n"
         "Compares ACTUAL against EXPECTED and prints all three figures; the chosen metric is\n"
         "marked with '*'.\n"
         "  --metric rms         RMS channel difference in 0..255 units, sqrt(mean((a-b)^2))\n"
         "  --metric max         largest absolute channel difference, 0..255\n"
         "  --metric perceptual  number of visibly different pixels, anti-aliasing ignored\n"
         "                       (pixelmatch: YIQ distance, threshold 0.1)   [default]\n"
         "  --tol X              largest accepted value of the metric [default 0]\n"
         "  --diff OUT.png       write a diff image: differences red, anti-aliasing yellow,\n"
         "                       over a faded copy of EXPECTED\n"
         "Exit status: 0 within tolerance, 1 different (or sizes differ, or OUT.png cannot be\n"
         "written), 2 bad usage or unreadable input.\n";
}

int runCompare(const std::vector<std::string>& args) {
  return runCompare(args, std::cout, std::cerr);
}

int runCompare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::vector<std::string> files;
  CompareMetric metric = CompareMetric::Perceptual;
  double tolerance = 0.0;
  std::optional<std::string> diffPath;
  try {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&](const char* option) -> const std::string& {
        if (i + 1 >= args.size())
          throw BadUsage("option " + std::string(option) + " needs a value");
        return args[++i];
      };
      if (a == "--help" || a == "-h") {
        out << compareUsage();
        return 0;
      } else if (a == "--metric") {
        try {
          metric = parseCompareMetric(value("--metric"));
        } catch (const BadUsage&) {
          throw;
        } catch (const std::invalid_argument& e) {
          throw BadUsage(std::string("--metric: ") + e.what());
        }
      } else if (a == "--tol") {
        tolerance = parseTolerance(value("--tol"));
      } else if (a == "--diff") {
        diffPath = value("--diff");
        try {
          checkOutputFile(*diffPath, "diff");
        } catch (const UsageError& e) {
          throw BadUsage(e.what());
        }
      } else if (a.size() > 1 && a[0] == '-') {
        throw BadUsage("unknown option '" + a + "'");
      } else {
        files.push_back(a);
      }
    }
    if (files.size() != 2) {
      throw BadUsage("expected two PNG files (EXPECTED and ACTUAL), got " +
                     std::to_string(files.size()));
    }
    if (diffPath) {
      try {
        checkNotAnInput(*diffPath, files, "diff");
      } catch (const UsageError& e) {
        throw BadUsage(e.what());
      }
    }
  } catch (const BadUsage& e) {
    err << "kinviz compare: " << e.what() << " (kinviz compare --help shows the usage)\n";
    return 2;
  }

  render::Image expected, actual;
  try {
    expected = readPng(files[0]);
    actual = readPng(files[1]);
  } catch (const PngFormatError& e) {
    err << "kinviz compare: " << e.what() << "\n";
    return 2;
  }

  render::Image diff;
  const CompareResult result = compareImages(expected, actual, {}, diffPath ? &diff : nullptr);
  out << formatCompareResult(result, metric, tolerance);
  const bool same = result.within(metric, tolerance);

  if (diffPath) {
    if (result.sizeMismatch) {
      err << "kinviz compare: " << shortPath(*diffPath)
          << ": not written, the image sizes differ\n";
    } else {
      try {
        writePng(*diffPath, diff);
      } catch (const IoError& e) {
        err << "kinviz compare: " << e.what() << "\n";
        return 1;
      }
    }
  }
  return same ? 0 : 1;
}

}  // namespace kinviz
