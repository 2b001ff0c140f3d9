#include "core/json_io.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/number_text.h"

namespace wc {

namespace {
// Rejects input nested deeper than this before parsing (nlohmann's parser recurses).
constexpr int kMaxDepth = 64;

void check_depth(const std::string& text, const std::string& file) {
  int depth = 0;
  bool in_string = false, escape = false;
  for (char c : text) {
    if (in_string) {
      if (escape) escape = false;
      else if (c == '\\') escape = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth)
        throw Error(file + ": nested deeper than " + std::to_string(kMaxDepth) + " levels");
    } else if (c == ']' || c == '}') --depth;
  }
}
}  // namespace

Json read_json_file(const std::filesystem::path& path) {
  const std::string text = read_input_file(path, 64u << 20, "a JSON file");
  check_depth(text, path.string());
  Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded()) {
    // Re-parse with exceptions for the position of the fault.
    try {
      Json again = Json::parse(text);
      (void)again;
    } catch (const Json::exception& e) {
      // parse_error, or out_of_range for a number too large for a double (fuzzer found).
      std::string what = e.what();
      const auto p = what.find("] ");
      throw Error(path.string() + ": malformed JSON (" +
                  (p == std::string::npos ? what : what.substr(p + 2)) + ")");
    }
    throw Error(path.string() + ": malformed JSON");
  }
  return j;
}

void write_json_file(const std::filesystem::path& path, const Json& j) {
  AtomicFile out(path);
  {
    std::ofstream o(out.temp());
    o << j.dump(2) << "\n";
    if (!o) throw Error(path.string() + ": cannot write");
  }
  out.commit();
}

void JsonView::fail(const std::string& what) const {
  throw Error(file_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + ": " + what);
}

bool JsonView::has(const std::string& key) const {
  return j_->is_object() && j_->contains(key);
}

JsonView JsonView::at(const std::string& key) const {
  expect_object();
  const std::string p = path_.empty() ? key : path_ + "." + key;
  auto it = j_->find(key);
  if (it == j_->end()) JsonView(*j_, file_, p).fail("missing");
  return JsonView(*it, file_, p);
}

JsonView JsonView::at(std::size_t i) const {
  expect_array();
  const std::string p = path_ + "[" + std::to_string(i) + "]";
  if (i >= j_->size()) JsonView(*j_, file_, p).fail("missing");
  return JsonView((*j_)[i], file_, p);
}

std::size_t JsonView::size() const {
  expect_array();
  return j_->size();
}

double JsonView::number() const {
  if (!j_->is_number()) fail("expected a number");
  const double v = j_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double JsonView::number(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) {
    fail("expected a number in [" + number_text(lo) + ", " + number_text(hi) + "], got " +
         number_text(v));
  }
  return v;
}

int JsonView::integer() const {
  if (!j_->is_number_integer()) {
    if (j_->is_number_float()) {
      const double d = j_->get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 2e9) return int(d);
    }
    fail("expected an integer");
  }
  if (j_->is_number_unsigned()) {
    const auto u = j_->get<std::uint64_t>();
    if (u > std::uint64_t(std::numeric_limits<int>::max())) fail("integer too large");
    return int(u);
  }
  const auto v = j_->get<std::int64_t>();
  if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min())
    fail("integer too large");
  return int(v);
}

int JsonView::integer(int lo, int hi) const {
  const int v = integer();
  if (v < lo || v > hi)
    fail("expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
         std::to_string(v));
  return v;
}

bool JsonView::boolean() const {
  if (!j_->is_boolean()) fail("expected true or false");
  return j_->get<bool>();
}

std::string JsonView::string() const {
  if (!j_->is_string()) fail("expected a string");
  return j_->get<std::string>();
}

void JsonView::expect_object() const {
  if (!j_->is_object()) fail("expected an object");
}

void JsonView::expect_array() const {
  if (!j_->is_array()) fail("expected an array");
}

void JsonView::allow_keys(std::initializer_list<const char*> allowed) const {
  expect_object();
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || it.key() == a;
    if (!ok) {
      const std::string p = path_.empty() ? it.key() : path_ + "." + it.key();
      JsonView(*j_, file_, p).fail("unknown key");
    }
  }
}

double JsonView::number_or(const std::string& key, double def) const {
  return has(key) ? at(key).number() : def;
}
int JsonView::integer_or(const std::string& key, int def) const {
  return has(key) ? at(key).integer() : def;
}
bool JsonView::boolean_or(const std::string& key, bool def) const {
  return has(key) ? at(key).boolean() : def;
}
std::string JsonView::string_or(const std::string& key, const std::string& def) const {
  return has(key) ? at(key).string() : def;
}

}  // namespace wc
