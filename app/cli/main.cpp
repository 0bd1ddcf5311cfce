#include "app/cli/cli.hpp"

int main(int argc, char** argv) {
  return kinviz::runCli(argc, argv);
}
