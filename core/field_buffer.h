// Work buffers reused across calls (a solver's scratch fields, a reader's frame).
#pragma once
#include "core/field.h"

namespace wc {

// Makes f a w x h field, keeping its storage (and whatever values it holds) when it already has
// that size: callers overwrite every pixel.
inline void ensure_size(Field& f, int w, int h) {
  if (f.width() != w || f.height() != h) f = Field(w, h);
}

}  // namespace wc
