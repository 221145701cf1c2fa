#include "core/image_io.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <string_view>
#include <vector>

#include "core/atomic_file.h"

namespace liondance::image_io {

namespace fs = std::filesystem;

namespace {

std::atomic<Codec*> g_codec{nullptr};
std::mutex g_load_mutex;

fs::path executable_folder() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

std::vector<fs::path> candidates() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("LIONDANCE_OIIO_PLUGIN"); env && *env) {
    out.emplace_back(env);
    return out;  // an explicit choice is not second-guessed
  }
  if (fs::path dir = executable_folder(); !dir.empty())
    out.push_back(dir.parent_path() / "lib" / "liondance" / "liondance-oiio.so");
#ifdef LIONDANCE_OIIO_PLUGIN_BUILD_PATH
  out.emplace_back(LIONDANCE_OIIO_PLUGIN_BUILD_PATH);
#endif
  return out;
}

Codec* load() {
  std::string tried;
  for (const fs::path& path : candidates()) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      tried += "\n  " + path.string() + ": no such file";
      continue;
    }
    // Never unloaded: the codec lives as long as the process.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      tried += "\n  " + path.string() + ": " + dlerror();
      continue;
    }
    using AbiFn = int (*)();
    using CodecFn = Codec* (*)();
    auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "liondance_oiio_abi"));
    auto make = reinterpret_cast<CodecFn>(dlsym(handle, "liondance_oiio_codec"));
    if (!abi || !make) {
      tried += "\n  " + path.string() + ": not a liondance OpenImageIO plugin";
      continue;
    }
    if (abi() != kAbiVersion) {
      tried += "\n  " + path.string() + ": built for interface version " + std::to_string(abi()) +
               ", this program needs " + std::to_string(kAbiVersion) + " (rebuild)";
      continue;
    }
    return make();
  }
  throw PluginError(
      "cannot load the OpenImageIO plugin (liondance-oiio.so), needed to read or "
      "write images other than EXR frames; looked in:" +
      tried + "\n(set LIONDANCE_OIIO_PLUGIN to its path)");
}

}  // namespace

Codec& codec() {
  if (Codec* c = g_codec.load(std::memory_order_acquire)) return *c;
  std::lock_guard<std::mutex> lock(g_load_mutex);
  if (Codec* c = g_codec.load(std::memory_order_relaxed)) return *c;
  Codec* c = load();
  g_codec.store(c, std::memory_order_release);
  return *c;
}

void write_file(const fs::path& path, const Raster& image, Depth depth,
                const Attributes& attributes) {
  Codec& c = codec();
  std::vector<unsigned char> bytes;
  try {
    bytes = c.encode(path.string(), image, depth, attributes);
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot write " + path.string() + ": " + e.what());
  }
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

bool loaded() {
  return g_codec.load(std::memory_order_acquire) != nullptr;
}

}  // namespace liondance::image_io
