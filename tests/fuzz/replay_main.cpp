// Replays inputs through a fuzz harness's LLVMFuzzerTestOneInput without libFuzzer, so that the
// regression inputs of tests/fuzz/regressions/<harness>/ run in every build (ctest fuzz_regressions_*).
//
//   fuzz_replay_<harness> [FILE | DIR | @dir:DIR]...
//
// FILE: one input. DIR: every regular file below it (sorted; README* skipped); a missing DIR counts
// as empty. @dir:DIR: the files of DIR packed into one input in the database harness's
// "@@@ NAME" format. A contract violation aborts (non-zero exit) naming the input.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", p.string().c_str());
    std::exit(2);
  }
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void feed(const std::string& label, const std::string& input, int& count) {
  std::fprintf(stderr, "replay: %s (%zu bytes)\n", label.c_str(), input.size());
  std::fflush(stderr);
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  ++count;
}
}  // namespace

int main(int argc, char** argv) {
  int count = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("@dir:", 0) == 0) {
      const fs::path d = arg.substr(5);
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(d))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      std::string packed;
      for (const auto& f : files) {
        const std::string name = f.filename().string();
        if (name.rfind("README", 0) == 0) continue;
        packed += "@@@ " + name + "\n" + slurp(f);
        if (!packed.empty() && packed.back() != '\n') packed += '\n';
      }
      feed(arg, packed, count);
      continue;
    }
    const fs::path p = arg;
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file() && e.path().filename().string().rfind("README", 0) != 0) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) feed(f.string(), slurp(f), count);
    } else if (fs::exists(p, ec)) {
      feed(p.string(), slurp(p), count);
    } else {
      std::fprintf(stderr, "replay: %s does not exist (no inputs)\n", p.string().c_str());
    }
  }
  std::printf("replayed %d input(s) without a contract violation\n", count);
  return 0;
}
