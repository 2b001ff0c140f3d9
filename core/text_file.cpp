#include "core/text_file.h"

#include <fstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace wc {

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  AtomicFile out(path);
  {
    std::ofstream f(out.temp(), std::ios::binary);
    f << text;
    if (!f.flush()) throw Error(path.string() + ": cannot write");
  }
  out.commit();
}

}  // namespace wc
