#include "app/cli.hpp"

#include <cstdio>

namespace kinviz {

int runCli(int, char**) {
  std::puts("kinviz: under construction");
  return 0;
}

}  // namespace kinviz
