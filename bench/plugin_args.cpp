#include "plugin_args.hpp"

#include <iostream>
#include <string_view>

#include "quadfault/matrix/plugin_loader.hpp"

namespace quadfault::bench {

std::vector<std::filesystem::path> take_plugin_args(int& argc, char** argv) {
  std::vector<std::filesystem::path> paths;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--plugin" && i + 1 < argc) {
      paths.emplace_back(argv[++i]);
    } else if (arg.starts_with("--plugin=")) {
      paths.emplace_back(arg.substr(9));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  argv[argc] = nullptr;
  return paths;
}

bool load_plugin_args(int& argc, char** argv) {
  try {
    matrix::load_plugins(take_plugin_args(argc, argv));
    return true;
  } catch (const matrix::PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
}

}  // namespace quadfault::bench
