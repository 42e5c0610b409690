#include "view/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "renderer/atomic_file.h"

namespace tcvol {

namespace {

constexpr const char* kHeader = "# tcvol recent files (newest first)";
constexpr std::size_t kMaxLine = 4096, kMaxBytes = 1 << 20;

}  // namespace

std::string RecentFiles::defaultFile() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state && *state == '/') return std::string(state) + "/tcvol/recent-files";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.local/state/tcvol/recent-files";
  return "";
}

std::string RecentFiles::load() {
  entries_.clear();
  if (file_.empty()) return "";
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(file_, ec)) return "";
  const std::string warn = "warning: the recent files list '" + file_ + "' is ignored: ";
  if (!fs::is_regular_file(file_, ec)) return warn + "not a regular file";
  if (fs::file_size(file_, ec) > kMaxBytes) return warn + "larger than 1 MB";
  std::ifstream in(file_, std::ios::binary);
  if (!in) return warn + "cannot be read";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find('\0') != std::string::npos) return warn + "it holds a NUL byte";
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line) || line != kHeader) return warn + "its first line is not '" + kHeader + "'";
  std::vector<std::string> got;
  while (std::getline(lines, line)) {
    if (line.size() > kMaxLine) return warn + "a line is longer than 4096 bytes";
    if (line.empty() || std::find(got.begin(), got.end(), line) != got.end()) continue;
    if (got.size() < kMaxRecent) got.push_back(line);
  }
  entries_ = std::move(got);
  return "";
}

void RecentFiles::add(const std::string& spec) {
  if (spec.empty() || spec.rfind("builtin:", 0) == 0 || spec.size() > kMaxLine) return;
  if (spec.find('\n') != std::string::npos || spec.find('\r') != std::string::npos) return;
  std::string s = spec;
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(spec, ec);
  if (!ec) s = abs.lexically_normal().string();
  entries_.erase(std::remove(entries_.begin(), entries_.end(), s), entries_.end());
  entries_.insert(entries_.begin(), s);
  if (entries_.size() > kMaxRecent) entries_.resize(kMaxRecent);
}

std::string RecentFiles::save() const {
  if (file_.empty()) return "";
  try {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(file_).parent_path(), ec);
    std::string text = std::string(kHeader) + "\n";
    for (auto& e : entries_) text += e + "\n";
    writeFileAtomically(file_, text);
  } catch (const std::exception& e) {
    return std::string("warning: the recent files list was not saved: ") + e.what();
  }
  return "";
}

}  // namespace tcvol
