#include "io/teem_util.h"

#include <teem/nrrd.h>

#include <cstdlib>

namespace tcvol::io_detail {

// biff's text has one line per call level, "[nrrd] function: message", the outermost first;
// the innermost message with any text is the cause.
std::string takeNrrdError() {
  char* err = biffGetDone(NRRD);
  std::string text = err ? err : "";
  std::free(err);
  std::string cause, line;
  for (char c : text + "\n") {
    if (c != '\n') { line += c; continue; }
    std::string msg = line;
    line.clear();
    auto key = msg.find("] ");
    if (msg.find('[') != std::string::npos && key != std::string::npos) msg = msg.substr(key + 2);
    auto colon = msg.find(": ");
    if (colon != std::string::npos && msg.find(' ') > colon) msg = msg.substr(colon + 2);
    else if (!msg.empty() && msg.back() == ':' && msg.find(' ') == std::string::npos) msg.clear();
    auto b = msg.find_first_not_of(" \t");
    if (b == std::string::npos) continue;
    msg = msg.substr(b);
    if (msg != "trouble") cause = msg;
  }
  return cause.empty() ? "teem could not read it" : cause;
}

}  // namespace tcvol::io_detail
