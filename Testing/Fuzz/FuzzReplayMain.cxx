// A main() for a fuzz target built without libFuzzer (any compiler, any build): runs the target
// on every file given, and on every file of every directory given, in sorted order, and prints
// what the reader made of each. A broken promise aborts (the target's check), so a crash, a
// sanitizer report or an abort fails the CTest test that replays the saved inputs.
//
//   FuzzStackReaderReplay FILE|DIR ...
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/stat.h>
#include <vector>

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace
{
void Collect(const std::string& path, std::vector<std::string>& files)
{
  struct stat s;
  if (::stat(path.c_str(), &s) != 0)
  {
    std::fprintf(stderr, "replay: %s: no such file or directory\n", path.c_str());
    std::exit(2);
  }
  if (!S_ISDIR(s.st_mode))
  {
    files.push_back(path);
    return;
  }
  std::vector<std::string> entries;
  if (DIR* dir = ::opendir(path.c_str()))
  {
    while (const dirent* e = ::readdir(dir))
    {
      if (e->d_name[0] != '.')
      {
        entries.push_back(path + "/" + e->d_name);
      }
    }
    ::closedir(dir);
  }
  std::sort(entries.begin(), entries.end());
  for (const std::string& entry : entries)
  {
    Collect(entry, files);
  }
}
} // namespace

int main(int argc, char** argv)
{
  ::setenv("CONFOCAL_FUZZ_VERBOSE", "1", 0); // the target prints what it read
  LLVMFuzzerInitialize(&argc, &argv);
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i)
  {
    Collect(argv[i], files);
  }
  if (files.empty())
  {
    std::fprintf(stderr, "usage: %s FILE|DIR ...\n", argv[0]);
    return 2;
  }
  for (const std::string& file : files)
  {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("%s (%zu bytes)\n", file.c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replayed %zu inputs: no crash, no broken promise\n", files.size());
  return 0;
}
