// Opening program modules (see media_loader.h).
#include "core/media_loader.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>

#include "core/error.h"

namespace wc {

namespace {

std::string executable_dir() {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  const std::string exe(buf, std::size_t(n));
  const auto slash = exe.rfind('/');
  return slash == std::string::npos ? "." : exe.substr(0, slash);
}

// dlerror() begins with the path it could not open: dropped, the message names it already.
std::string load_error(const std::string& path) {
  const char* e = ::dlerror();
  std::string s = e ? e : "unknown dlopen error";
  if (s.rfind(path + ": ", 0) == 0) s = s.substr(path.size() + 2);
  return s;
}

}  // namespace

std::string module_location(const char* file, const char* env_var) {
  const char* env = std::getenv(env_var);
  if (env && *env) return env;
  return executable_dir() + "/" + file;
}

void* module_entry(const char* file, const char* env_var, const char* entry, const char* purpose) {
  const std::string path = module_location(file, env_var);
  // RTLD_LOCAL: the libraries' symbols stay out of the program's namespace. The handle is
  // never closed (the libraries' own threads and atexit handlers outlive any use).
  void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h)
    throw Error(path + ": cannot load the module (" + load_error(path) + "), needed " + purpose);
  void* sym = ::dlsym(h, entry);
  if (!sym)
    throw Error(path + ": not this build's module (no " + entry + "; rebuild watercast), needed " +
                purpose);
  return sym;
}

}  // namespace wc
