#pragma once
// Files and text from outside, taken defensively (README.md, "Reliability"): only regular
// files are opened (a FIFO would block in open(), /dev/zero never ends), text lines have a
// length limit, and what a file said is escaped before it goes into a message.
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>

namespace tcvol {

// Throws Error("cannot open WHAT 'PATH': <reason>") unless `path` is an existing regular file
// that can be read (the system's reason, e.g. "Permission denied"; "it is a FIFO", "it is a
// directory", "it is a device").
void requireRegularFile(const std::string& path, const std::string& what);

// Longest text line the parsers take (events, transfer functions, camera paths, headers).
constexpr std::size_t kMaxLineLength = 4096;

// std::getline with a limit: false at the end of input; throws Error "SOURCE:LINE: line
// longer than N bytes" for a longer line (without reading the rest of it).
bool getLineLimited(std::istream& in, std::string& line, const std::string& source, int lineNo,
                    std::size_t maxLength = kMaxLineLength);

// `s` for a one-line message: control bytes (below 0x20, and 0x7f) as \xNN, cut to `maxLength`
// characters with "..." after.
std::string escapeForMessage(std::string_view s, std::size_t maxLength = 64);

// A number for a message: %.4g (so 1e-308 is "1e-308", not 300 digits).
std::string shortNumber(double v);

}  // namespace tcvol
