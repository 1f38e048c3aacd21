// A benchmark's command line: options each followed by its value, read in order.
//
//   for (BenchArguments args(argc, argv); args.next();) {
//     if (args.option() == "--dx") dx = std::stod(args.value());
//     else throw std::invalid_argument("unknown option " + args.option());
//   }
#pragma once

#include <stdexcept>
#include <string>

namespace sphwall::bench {

class BenchArguments {
 public:
  BenchArguments(int argc, char** argv) : argc_(argc), argv_(argv) {}

  // Moves to the next option; false after the last.
  bool next() {
    if (++k_ >= argc_) return false;
    option_ = argv_[k_];
    return true;
  }
  const std::string& option() const { return option_; }
  // The current option's value (the next word); throws when the command line ends first.
  std::string value() {
    if (k_ + 1 >= argc_) throw std::invalid_argument(option_ + " needs a value");
    return argv_[++k_];
  }

 private:
  int argc_;
  char** argv_;
  int k_ = 0;
  std::string option_;
};

}  // namespace sphwall::bench
