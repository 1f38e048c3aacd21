// The figures (figures.hpp) for a command or report that draws: the module's entry point when
// the program links it (the tests), else libsphwall_figures.so loaded from beside the
// executable. The module is never unloaded (RTLD_NODELETE): VTK is loaded once a process
// however many reports it writes.
#pragma once

#include <memory>
#include <stdexcept>

#include "report/figures.hpp"

namespace sphwall {

class FiguresModule {
 public:
  // Throws std::runtime_error naming the file and the loader's message when the module is
  // missing or is not the build's.
  FiguresModule();
  report::Figures* operator->() const { return figures_.get(); }
  report::Figures& operator*() const { return *figures_; }

 private:
  std::unique_ptr<report::Figures> figures_;
};

}  // namespace sphwall
