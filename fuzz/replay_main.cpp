// Replay driver: the `main` that turns a libFuzzer target into an ordinary program, so GCC builds
// and ctest run every target over its corpus without libFuzzer (STYLE.md 8).
//
//   replay_TARGET PATH...      each PATH a file or a directory (its regular files, sorted)
//   replay_TARGET --for SECONDS PATH...
//                              replays the inputs over and over for SECONDS and prints the
//                              executions per second (bench/fuzz_exec_rate.sh)
//
// A target reports a finding by aborting; the name of the file being replayed is printed first,
// so the failing input is the last name on stderr. Exit 0 when every input ran; 2 on bad usage.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

std::vector<std::filesystem::path> inputs_of(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(path)) {
    for (const auto& entry : std::filesystem::directory_iterator(path))
      if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  int first = 1;
  double seconds = 0;
  if (argc > 2 && std::string(argv[1]) == "--for") {
    seconds = std::atof(argv[2]);
    first = 3;
  }
  if (argc <= first || (first == 3 && !(seconds > 0))) {
    std::fprintf(stderr, "usage: %s [--for SECONDS] FILE_OR_DIR...\n", argv[0]);
    return 2;
  }
  if (seconds > 0) {
    std::vector<std::vector<char>> inputs;
    for (int i = first; i < argc; ++i)
      for (const auto& file : inputs_of(argv[i])) {
        std::ifstream in(file, std::ios::binary);
        inputs.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      }
    if (inputs.empty()) return 2;
    using clock = std::chrono::steady_clock;
    auto start = clock::now();
    std::size_t runs = 0;
    double elapsed = 0;
    while (elapsed < seconds) {
      for (const auto& bytes : inputs)
        LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      runs += inputs.size();
      elapsed = std::chrono::duration<double>(clock::now() - start).count();
    }
    std::printf("%zu executions of %zu inputs in %.2f s: %.0f/s\n", runs, inputs.size(), elapsed,
                runs / elapsed);
    return 0;
  }
  std::size_t count = 0;
  for (int i = first; i < argc; ++i) {
    if (!std::filesystem::exists(argv[i])) {
      std::fprintf(stderr, "%s: no such file or directory\n", argv[i]);
      return 2;
    }
    for (const auto& file : inputs_of(argv[i])) {
      std::ifstream in(file, std::ios::binary);
      std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
      std::fprintf(stderr, "replay %s (%zu bytes)\n", file.c_str(), bytes.size());
      LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      ++count;
    }
  }
  std::printf("replayed %zu inputs, no finding\n", count);
  return count == 0 ? 2 : 0;  // an empty corpus replays nothing: a misconfiguration, not a pass
}
