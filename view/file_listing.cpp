#include "view/file_listing.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "io/format_registry.h"

namespace tcvol {

namespace fs = std::filesystem;

bool isVolumeFileName(const std::string& name) { return formatByExtension(name) != nullptr; }

std::string parentFolder(const std::string& folder) {
  const fs::path p = fs::path(folder).lexically_normal();
  const fs::path parent = (p.has_filename() ? p : p.parent_path()).parent_path();
  return parent.empty() ? p.string() : parent.string();
}

FolderListing listFolder(const std::string& folder, bool allFiles, bool hidden) {
  FolderListing out;
  std::error_code ec;
  fs::path dir = fs::absolute(folder.empty() ? fs::path(".") : fs::path(folder), ec).lexically_normal();
  if (dir.has_parent_path() && !dir.has_filename()) dir = dir.parent_path();  // no trailing slash
  out.folder = dir.string();
  fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    out.error = "cannot read '" + out.folder + "': " + ec.message();
    return out;
  }
  for (const fs::directory_entry& e : it) {
    const std::string name = e.path().filename().string();
    if (!hidden && !name.empty() && name[0] == '.') continue;
    std::error_code e2;
    const bool isDir = e.is_directory(e2);
    if (e2) continue;
    if (!isDir && (!e.is_regular_file(e2) || e2)) continue;
    if (!isDir && !allFiles && !isVolumeFileName(name)) continue;
    out.entries.push_back({name, isDir});
  }
  auto lower = [](std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  std::sort(out.entries.begin(), out.entries.end(), [&](const FolderEntry& a, const FolderEntry& b) {
    if (a.folder != b.folder) return a.folder;
    const std::string la = lower(a.name), lb = lower(b.name);
    return la != lb ? la < lb : a.name < b.name;
  });
  return out;
}

}  // namespace tcvol
