#pragma once
// The one table of file formats (docs/file-formats.md): each entry has a name, the file
// name endings it claims (or that it reads folders), a probe of the first bytes, a reader
// and, where the format has one, a writer. loadVolume, `tcvol info`, `render`, `view`,
// `convert` and the viewer's data panel all go through it.
#include <functional>
#include <string>
#include <vector>

#include "io/volume_io.h"

namespace tcvol {

struct FormatEntry {
  std::string name;                     // "NRRD", "DICOM series", ...
  std::vector<std::string> extensions;  // lower case, with the dot: ".nii.gz", ".nii"
  bool readsFolders = false;            // a folder is handed to this reader if its probe accepts it
  // True when the first bytes of a file (up to kProbeBytes, fewer for a short file) are this
  // format's. Empty: the format has no signature (chosen by extension only).
  std::function<bool(const std::string& head)> probe;
  std::function<LoadedVolume(const std::string& path, const LoadOptions& opts)> read;
  std::function<void(const Volume& vol, const std::string& path)> write;  // empty: read only
  std::string library;  // which library reads (and writes) it
};

constexpr std::size_t kProbeBytes = 1024;

const std::vector<FormatEntry>& formatRegistry();

// The entry whose extension ends `path` (case-insensitive; the longest match wins), or null.
const FormatEntry* formatByExtension(const std::string& path);
// The entry for an existing file or folder: a folder goes to the folder readers whose probe
// accepts one of its files; a file to its extension's entry, else to the first probe that
// accepts its first bytes. Throws Error (one line, listing the formats) when none fits.
const FormatEntry& formatFor(const std::string& path, const LoadOptions& opts);
// The entry that writes `path` by its extension; throws Error listing the writable formats.
const FormatEntry& writerFor(const std::string& path);

// "NRRD (.nrrd .nhdr), NIfTI (.nii .nii.gz), ..., DICOM series (folder, .dcm)".
std::string formatListText();
std::string writableFormatListText();
// The file name without the registry's extension ("ch2.nii.gz" -> "ch2").
std::string stripFormatExtension(const std::string& name);

}  // namespace tcvol
