// Writing frame t's image on a second thread while frame t + 1 is authored and rendered
// (`watercast render`, docs/rendering.md "Per-frame overhead"): the film is handed over,
// write_film writes it atomically as it does in line (temporary name, rename), and the
// write's outcome is taken back on the calling thread by wait(), which rethrows its error,
// so a frame that cannot be written still fails the run with its one-line message and no
// partial file. One write is in flight at a time: submit() waits for the one before.
#pragma once
#include <exception>
#include <filesystem>
#include <functional>
#include <thread>

#include "render/film.h"

namespace wc {

class FilmWriter {
 public:
  FilmWriter() = default;
  // Waits for a write in flight; its error, if any, is dropped (the caller is leaving
  // through another error, or has called wait()).
  ~FilmWriter();
  FilmWriter(const FilmWriter&) = delete;
  FilmWriter& operator=(const FilmWriter&) = delete;

  // Waits for the write before (rethrowing its error, as wait()), then starts writing `film`
  // to `file`; `done` runs on the calling thread in the wait() that sees it written.
  void submit(Film film, std::filesystem::path file, OutputOptions options,
              std::function<void()> done = {});
  // Waits for the write in flight (none: returns), runs its `done`, or rethrows its error.
  void wait();

 private:
  std::thread thread_;
  Film film_;
  std::exception_ptr error_;
  std::function<void()> done_;
};

}  // namespace wc
