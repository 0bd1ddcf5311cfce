#include "app/cli/cli.hpp"

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/version.hpp"
#include "app/commands/compare_command.hpp"
#include "app/commands/plot_command.hpp"
#include "app/commands/render_commands.hpp"
#include "app/commands/scene_commands.hpp"
#include "app/io/temp_cleanup.hpp"
#include "app/viewer/viewer.hpp"
#include "kinematics/motion/did_you_mean.hpp"

namespace kinviz {

namespace {

const char* kUsage =
    "usage: kinviz [COMMAND] [ARGS...]\n"
    "\n"
    "With no command: renders the default example two_link to out/two_link/.\n"
    "\n"
    "commands:\n"
    "  examples                 list the built-in example scenes\n"
    "  check SCENE              validate a scene and summarise it\n"
    "  eval SCENE --time T      print the state at time T (--json for JSON; --times A:B:STEP\n"
    "                           with --json or --csv for a table)\n"
    "  render SCENE             render an animation (PNG frames, --video for MP4/WebM/GIF)\n"
    "  figure SCENE -o F.png    render one print-quality still (--times for a stroboscope)\n"
    "  plot SCENE -o F.png      plot quantities (--y Q1,Q2) over time or against another\n"
    "  compare A.png B.png      compare two images (rms, max, perceptual)\n"
    "  view SCENE               open the interactive viewer (window with a control panel)\n"
    "\n"
    "SCENE is a built-in example name (see 'kinviz examples') or a path to a YAML file.\n"
    "Every command has --help; --version prints the version.\n";

int runCliCommand(int argc, char** argv);

}  // namespace

int runCli(int argc, char** argv) {
  installTemporaryFileCleanup();
  try {
    return runCliCommand(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "kinviz: out of memory (see docs/limits.md for the sizes kinviz accepts)\n";
    return 1;
  }
}

namespace {

int runCliCommand(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) return runMainJob();
  const std::string command = words.front();
  const std::vector<std::string> rest(words.begin() + 1, words.end());
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (command == "--version") {
    std::printf("kinviz %s\n", std::string(version()).c_str());
    return 0;
  }
  if (command == "examples") return runExamples(rest);
  if (command == "check") return runCheck(rest);
  if (command == "eval") return runEval(rest);
  if (command == "compare") return runCompare(rest);
  if (command == "render") return runRender(rest);
  if (command == "figure") return runFigure(rest);
  if (command == "plot") return runPlot(rest);
  if (command == "view") return runView(rest);
  const std::vector<std::string> commands = {"examples", "check",  "eval", "compare",
                                             "render",   "figure", "plot", "view"};
  std::cerr << "kinviz: unknown command '" << command << "'" << didYouMean(command, commands)
            << "\n"
            << kUsage;
  return 2;
}

}  // namespace

}  // namespace kinviz
