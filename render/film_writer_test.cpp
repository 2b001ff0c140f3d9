// render/film_writer.cpp: the image written on a second thread is the file write_film writes
// in line, byte for byte; done() runs on the caller's thread at wait(); a failed write is
// rethrown by wait() (one line naming the file) and leaves no file behind; a writer destroyed
// with a write in flight finishes it.
#include "render/film_writer.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

Film test_film(int w, int h, float k) {
  Film f(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = f.index(x, y);
      f.beauty[i] = {k * x, 0.2f, 0.05f * y};
      f.z[i] = 3.f + x;
      f.normal[i] = {0, 0, 1};
    }
  f.metadata["watercast:settings"] = "0123456789abcdef";
  return f;
}

std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FilmWriter, WritesWhatWriteFilmWrites) {
  test_support::TempDir tmp("film_writer");
  write_film(test_film(7, 5, 0.1f), tmp.path / "inline.exr", {});
  write_film(test_film(7, 5, 0.3f), tmp.path / "inline2.png", {});
  FilmWriter w;
  int done = 0;
  const std::thread::id caller = std::this_thread::get_id();
  std::thread::id ran_on;
  w.submit(test_film(7, 5, 0.1f), tmp.path / "bg.exr", {}, [&] {
    ++done;
    ran_on = std::this_thread::get_id();
  });
  w.submit(test_film(7, 5, 0.3f), tmp.path / "bg2.png", {}, [&] { done += 10; });
  EXPECT_EQ(done, 1);  // the first write was waited for by the second submit
  w.wait();
  EXPECT_EQ(done, 11);
  EXPECT_EQ(ran_on, caller);
  w.wait();  // nothing in flight: nothing happens
  EXPECT_EQ(done, 11);
  EXPECT_EQ(bytes(tmp.path / "bg.exr"), bytes(tmp.path / "inline.exr"));
  EXPECT_EQ(bytes(tmp.path / "bg2.png"), bytes(tmp.path / "inline2.png"));
  EXPECT_FALSE(bytes(tmp.path / "bg.exr").empty());
}

TEST(FilmWriter, AFailedWriteIsRethrownAndLeavesNoFile) {
  test_support::TempDir tmp("film_writer");
  const auto blocked = tmp.path / "not_a_dir";
  std::ofstream(blocked) << "a file where the folder should be";
  const auto target = blocked / "f.exr";
  FilmWriter w;
  bool done = false;
  w.submit(test_film(4, 3, 0.1f), target, {}, [&] { done = true; });
  try {
    w.wait();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(target.string()), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_FALSE(done);
  EXPECT_FALSE(std::filesystem::exists(target));
  // The next write goes ahead.
  w.submit(test_film(4, 3, 0.1f), tmp.path / "ok.exr", {});
  w.wait();
  EXPECT_TRUE(std::filesystem::exists(tmp.path / "ok.exr"));
}

TEST(FilmWriter, DestroyedInFlightFinishesTheWrite) {
  test_support::TempDir tmp("film_writer");
  {
    FilmWriter w;
    w.submit(test_film(9, 4, 0.2f), tmp.path / "late.exr", {});
  }
  EXPECT_TRUE(std::filesystem::exists(tmp.path / "late.exr"));
  for (const auto& e : std::filesystem::directory_iterator(tmp.path))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace wc
