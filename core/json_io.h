// JSON files with errors that name the file and the field path:
//   "scenes/river.json: layers[2].overlap: expected a number"
#pragma once
#include <filesystem>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

namespace wc {

using Json = nlohmann::json;

// Parses a JSON file. Errors (missing, a folder, malformed, nested too deeply) name the file.
Json read_json_file(const std::filesystem::path& path);
// Atomic, pretty-printed.
void write_json_file(const std::filesystem::path& path, const Json& j);

// A read-only view of a JSON value that knows its path, for checked reading.
class JsonView {
 public:
  JsonView(const Json& j, std::string file, std::string path = "")
      : j_(&j), file_(std::move(file)), path_(std::move(path)) {}

  const Json& raw() const { return *j_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  bool has(const std::string& key) const;
  JsonView at(const std::string& key) const;  // required member
  JsonView at(std::size_t i) const;           // array element
  std::size_t size() const;                   // array length (must be an array)

  double number() const;
  double number(double lo, double hi) const;  // also checks the range
  int integer() const;
  int integer(int lo, int hi) const;
  bool boolean() const;
  std::string string() const;
  void expect_object() const;
  void expect_array() const;
  // Rejects any key not in `allowed`.
  void allow_keys(std::initializer_list<const char*> allowed) const;

  // Optional members with defaults.
  double number_or(const std::string& key, double def) const;
  int integer_or(const std::string& key, int def) const;
  bool boolean_or(const std::string& key, bool def) const;
  std::string string_or(const std::string& key, const std::string& def) const;

  // Throws Error "<file>: <path>: <what>".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  const Json* j_;
  std::string file_, path_;
};

}  // namespace wc
