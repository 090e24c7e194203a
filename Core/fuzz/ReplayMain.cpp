// Runs the fuzz target's inputs without libFuzzer, so that ctest replays the
// regressions in every build (with OpenMP, where the target also checks
// that several threads give one thread's bits): each argument is a file, or
// a directory whose files (README aside) are all replayed. An input that
// fails aborts, as under libFuzzer.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
  std::vector<std::filesystem::path> files;
  for (int a = 1; a < argc; ++a)
  {
    const std::filesystem::path p(argv[a]);
    if (std::filesystem::is_directory(p))
    {
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.is_regular_file() && e.path().filename() != "README")
          files.push_back(e.path());
    }
    else
      files.push_back(p);
  }
  if (files.empty())
  {
    std::fprintf(stderr, "no inputs to replay\n");
    return 1;
  }
  for (const auto& f : files)
  {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    std::printf("replayed %s (%zu bytes)\n", f.filename().string().c_str(), bytes.size());
  }
  return 0;
}
