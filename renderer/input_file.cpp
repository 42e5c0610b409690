#include "renderer/input_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "renderer/error.h"

namespace tcvol {

void requireRegularFile(const std::string& path, const std::string& what) {
  const std::string head = "cannot open " + what + " '" + escapeForMessage(path, 200) + "': ";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(head + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw Error(head + "it is a directory");
  if (S_ISFIFO(st.st_mode)) throw Error(head + "it is a FIFO, not a regular file");
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) throw Error(head + "it is a device, not a regular file");
  if (!S_ISREG(st.st_mode)) throw Error(head + "not a regular file");
  if (::access(path.c_str(), R_OK) != 0) throw Error(head + std::strerror(errno));
}

bool getLineLimited(std::istream& in, std::string& line, const std::string& source, int lineNo, std::size_t maxLength) {
  line.clear();
  std::istream::sentry ok(in, true);
  if (!ok) return false;
  std::streambuf* sb = in.rdbuf();
  for (;;) {
    const int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(line.empty() ? (std::ios::eofbit | std::ios::failbit) : std::ios::eofbit);
      return !line.empty();
    }
    if (c == '\n') return true;
    if (line.size() >= maxLength)
      throw Error(source + ":" + std::to_string(lineNo) + ": line longer than " + std::to_string(maxLength) + " bytes");
    line.push_back(static_cast<char>(c));
  }
}

std::string escapeForMessage(std::string_view s, std::size_t maxLength) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (out.size() >= maxLength) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out.push_back(static_cast<char>(c));  // UTF-8 sequences pass; a terminal shows them
    }
  }
  return out;
}

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace tcvol
