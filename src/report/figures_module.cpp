#include "report/figures_module.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <filesystem>

// Weak: null unless the program links the module's source (figures.hpp).
extern "C" sphwall::report::Figures* sphwall_figures() __attribute__((weak));

namespace sphwall {

namespace {

// The module beside the executable (the build folder holds both).
std::filesystem::path module_path() {
  std::error_code error;
  const auto executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return report::kFiguresModule;  // the loader's own search path
  return executable.parent_path() / report::kFiguresModule;
}

report::FiguresEntryPoint load_entry_point() {
  if (sphwall_figures != nullptr) return sphwall_figures;
  const std::filesystem::path path = module_path();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (handle == nullptr) {
    throw std::runtime_error(fmt::format(
        "cannot load the renderer module {}: {}; the build writes it beside the sphwall "
        "executable (scripts/build.sh)",
        path.string(), dlerror()));
  }
  auto entry =
      reinterpret_cast<report::FiguresEntryPoint>(dlsym(handle, report::kFiguresEntryPoint));
  if (entry == nullptr) {
    throw std::runtime_error(fmt::format("{}: no entry point {}: not this build's module",
                                         path.string(), report::kFiguresEntryPoint));
  }
  return entry;
}

}  // namespace

FiguresModule::FiguresModule() : figures_(load_entry_point()()) {}

}  // namespace sphwall
