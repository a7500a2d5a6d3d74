// rotkit-gen: writes rotkit's correctly rounded sin/cos look-up tables as a C99 or C++17 header.
//   rotkit-gen                          256-entry Q15 {sin, cos} table to standard output
//   rotkit-gen -t float -n 1024 -f sin -o sin_f32.h
// Exit status: 0 success, 1 the table or the output could not be written, 2 bad arguments.
//
// -o FILE never leaves a partial or stale file: the header is written completely to a new
// temporary file in FILE's directory (same file system, so rename is atomic on POSIX), flushed,
// and renamed over FILE only once it is complete. On any failure the temporary file is removed
// and FILE is untouched. Arguments are checked before any file is opened.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "generate.hpp"
#include "options.hpp"

namespace {

constexpr int exit_failure = 1;
constexpr int exit_usage = 2;

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(w);
  }
  return true;
}

// Writes `text` to `path` atomically; on failure returns false with errno's text in `why`.
bool write_file_atomically(const std::string& path, const std::string& text, std::string& why) {
  std::string tmp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) {
    why = std::string("cannot create a temporary file next to it: ") + std::strerror(errno);
    return false;
  }
  // mkstemp creates mode 0600; give the result the mode a new file would get (0666 & ~umask).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  bool ok = ::fchmod(fd, static_cast<mode_t>(0666) & ~mask) == 0 && write_all(fd, text) && ::fsync(fd) == 0;
  int err = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && ::rename(tmp.c_str(), path.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    why = std::strerror(err);
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const rotkit_gen::parse_result r = rotkit_gen::parse_options(argc, argv);
  if (!r.ok()) {
    std::fprintf(stderr, "rotkit-gen: error: %s\nTry 'rotkit-gen --help' for more information.\n", r.error.c_str());
    return exit_usage;
  }
  if (r.act == rotkit_gen::action::help) {
    std::fputs(rotkit_gen::usage().c_str(), stdout);
    return std::fflush(stdout) == 0 ? 0 : exit_failure;
  }
  if (r.act == rotkit_gen::action::version) {
    std::fputs("rotkit-gen " ROTKIT_GEN_VERSION "\n", stdout);
    return std::fflush(stdout) == 0 ? 0 : exit_failure;
  }
  std::string text;
  std::string error;
  if (!rotkit_gen::generate_header(r.opts, text, error)) {
    std::fprintf(stderr, "rotkit-gen: error: %s\n", error.c_str());
    return exit_failure;
  }
  if (r.opts.output.empty()) {
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
      std::fprintf(stderr, "rotkit-gen: error: writing to standard output failed: %s\n", std::strerror(errno));
      return exit_failure;
    }
    return 0;
  }
  std::string why;
  if (!write_file_atomically(r.opts.output, text, why)) {
    std::fprintf(stderr, "rotkit-gen: error: cannot write '%s': %s (nothing written)\n", r.opts.output.c_str(),
                 why.c_str());
    return exit_failure;
  }
  return 0;
}
