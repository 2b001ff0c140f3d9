// Packing the multi-layer levels of a frame into a spool record (level_record.h).
#include "recon/level_record.h"

#include <cstring>

namespace wc {

std::size_t level_record_bytes(const std::vector<std::pair<int, int>>& sizes) {
  std::size_t n = 0;
  for (const auto& [w, h] : sizes) n += 3 * std::size_t(w) * std::size_t(h) * sizeof(float);
  return n;
}

void pack_levels(const VelocityFrame& f, char* record) {
  char* p = record;
  for (std::size_t i = 0; i < f.rebuilt.size(); ++i)
    for (const Field* c : {f.rebuilt[i], f.u[i], f.v[i]}) {
      std::memcpy(p, c->data(), c->size() * sizeof(float));
      p += c->size() * sizeof(float);
    }
}

void unpack_levels(const std::vector<char>& buf, const std::vector<std::pair<int, int>>& sizes,
                   LevelFields& l) {
  const std::size_t L = sizes.size();
  l.rebuilt.resize(L), l.u.resize(L), l.v.resize(L);
  l.frame.rebuilt.clear(), l.frame.u.clear(), l.frame.v.clear();
  const char* p = buf.data();
  for (std::size_t i = 0; i < L; ++i)
    for (Field* c : {&l.rebuilt[i], &l.u[i], &l.v[i]}) {
      if (c->width() != sizes[i].first || c->height() != sizes[i].second)
        *c = Field(sizes[i].first, sizes[i].second);
      std::memcpy(c->data(), p, c->size() * sizeof(float));
      p += c->size() * sizeof(float);
      (c == &l.rebuilt[i] ? l.frame.rebuilt : c == &l.u[i] ? l.frame.u : l.frame.v).push_back(c);
    }
}

}  // namespace wc
