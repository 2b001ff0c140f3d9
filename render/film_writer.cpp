// The film written on a second thread (see film_writer.h).
#include "render/film_writer.h"

#include <utility>

namespace wc {

FilmWriter::~FilmWriter() {
  if (thread_.joinable()) thread_.join();
}

void FilmWriter::submit(Film film, std::filesystem::path file, OutputOptions options,
                        std::function<void()> done) {
  wait();
  film_ = std::move(film);
  done_ = std::move(done);
  error_ = nullptr;
  thread_ = std::thread([this, file = std::move(file), options] {
    try {
      write_film(film_, file, options);
    } catch (...) {
      error_ = std::current_exception();
    }
  });
}

void FilmWriter::wait() {
  if (!thread_.joinable()) return;
  thread_.join();
  film_ = Film();
  std::function<void()> done = std::move(done_);
  done_ = nullptr;
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  if (done) done();
}

}  // namespace wc
