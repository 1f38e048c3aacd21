#include "studies/variant_command.hpp"

namespace sphwall {

std::filesystem::path own_executable() {
  // A rebuilt executable replaces the file this process runs from; the link then names the
  // path with " (deleted)" appended, and the path holds the new build.
  std::string path = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string deleted = " (deleted)";
  if (path.ends_with(deleted)) path.erase(path.size() - deleted.size());
  return path;
}

std::vector<std::string> variant_arguments(const Variant& variant,
                                           const std::filesystem::path& sweep_folder, int threads) {
  const std::string folder = std::filesystem::absolute(sweep_folder / variant.name).string();
  std::vector<std::string> args{own_executable().string(), "run"};
  if (variant.resume) {
    args.insert(args.end(), {"--resume", folder});
  } else {
    args.insert(args.end(), {variant.scene.string(), "-o", folder, "--overwrite"});
  }
  args.push_back("--quiet");
  if (variant.report) args.push_back("--report");
  if (threads > 0) {
    args.push_back("--threads");
    args.push_back(std::to_string(threads));
  }
  if (variant.resume) return args;  // the run's own scene.resolved.toml holds its overrides
  for (const auto& o : variant.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  return args;
}

std::string shell_quote(const std::string& word) {
  const bool safe = !word.empty() && word.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-./=:,+@%") == std::string::npos;
  if (safe) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shell_command(const std::vector<std::string>& arguments) {
  std::string line;
  for (const auto& a : arguments) {
    if (!line.empty()) line += ' ';
    line += shell_quote(a);
  }
  return line;
}

}  // namespace sphwall
