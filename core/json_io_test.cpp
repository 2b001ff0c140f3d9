#include "core/json_io.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "tests/support/errors.h"

namespace fs = std::filesystem;

namespace wc {
namespace {

using test_support::error_of;

TEST(JsonView, ErrorsNameFileAndFieldPath) {
  const Json j = Json::parse(R"({"layers": [{"overlap": 50}, {"overlap": "wide"}], "fps": 25})");
  JsonView v(j, "scenes/river.json");
  EXPECT_EQ(v.at("layers").at(0).at("overlap").integer(), 50);
  EXPECT_EQ(error_of([&] { v.at("layers").at(1).at("overlap").number(); }),
            "scenes/river.json: layers[1].overlap: expected a number");
  EXPECT_EQ(error_of([&] { v.at("layers").at(2); }), "scenes/river.json: layers[2]: missing");
  EXPECT_EQ(error_of([&] { v.allow_keys({"layers"}); }), "scenes/river.json: fps: unknown key");
  EXPECT_EQ(error_of([&] { v.at("fps").number(30, 60); }),
            "scenes/river.json: fps: expected a number in [30, 60], got 25");
  EXPECT_EQ(v.number_or("missing", 4.5), 4.5);
}

TEST(JsonFile, RejectsMalformedDeepAndMissingFiles) {
  const fs::path dir = fs::temp_directory_path() / ("wc_json_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "bad.json") << "{\"a\": [1, 2,";
  std::ofstream(dir / "deep.json") << std::string(100000, '[') << std::string(100000, ']');
  EXPECT_NE(error_of([&] { read_json_file(dir / "bad.json"); }).find("malformed JSON"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_json_file(dir / "deep.json"); }).find("nested deeper"),
            std::string::npos);
  // A number too large for a double (found by the fuzzer: nlohmann throws out_of_range).
  std::ofstream(dir / "huge.json") << "{\"width\": 3e333333333}";
  EXPECT_NE(error_of([&] { read_json_file(dir / "huge.json"); }).find("huge.json: malformed JSON"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_json_file(dir / "nope.json"); }).find("no such file"),
            std::string::npos);
  EXPECT_NE(error_of([&] { read_json_file(dir); }).find("is a folder"), std::string::npos);
  write_json_file(dir / "ok.json", Json{{"x", 1}});
  EXPECT_EQ(read_json_file(dir / "ok.json")["x"], 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wc
