#include "io/format_registry.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <zlib.h>

#include "io/dicom_series.h"
#include "io/file_util.h"
#include "io/format_readers.h"
#include "io/image_formats.h"
#include "io/volume_writers.h"

namespace tcvol {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool startsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

// The first bytes of a file, through zlib so that a gzip file shows its content.
std::string headOf(const std::string& path, bool gunzip) {
  std::string buf(kProbeBytes, '\0');
  if (gunzip) {
    gzFile f = gzopen(path.c_str(), "rb");
    if (!f) return "";
    int n = gzread(f, buf.data(), static_cast<unsigned>(buf.size()));
    gzclose(f);
    buf.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return buf;
  }
  std::ifstream in(path, std::ios::binary);
  in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
  buf.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return buf;
}

bool isNifti1(const std::string& h) { return h.size() >= 348 && std::memcmp(h.data() + 344, "n+1", 4) == 0; }
bool isNifti2(const std::string& h) { return h.size() >= 12 && std::memcmp(h.data() + 4, "n+2\0\r\n\032\n", 8) == 0; }
bool isDicom(const std::string& h) { return h.size() >= 132 && std::memcmp(h.data() + 128, "DICM", 4) == 0; }
bool isTiff(const std::string& h) {
  return h.size() >= 4 && (std::memcmp(h.data(), "II*\0", 4) == 0 || std::memcmp(h.data(), "MM\0*", 4) == 0 ||
                           std::memcmp(h.data(), "II+\0", 4) == 0 || std::memcmp(h.data(), "MM\0+", 4) == 0);
}

LoadedVolume wrap(Volume v) {
  LoadedVolume out;
  out.volume = std::move(v);
  return out;
}

// NIfTI-1 (niftilib) or NIfTI-2 (VTK), by the header's first bytes.
LoadedVolume readAnyNifti(const std::string& path) {
  io_detail::requireReadableFile(path);
  const std::string h = headOf(path, true);
  if (isNifti2(h)) {
    LoadedVolume v = wrap(readNifti2(path));
    v.details.push_back("version:     NIfTI-2");
    return v;
  }
  return wrap(readNifti(path));
}

std::vector<FormatEntry> makeRegistry() {
  std::vector<FormatEntry> r;
  r.push_back({"NRRD", {".nrrd", ".nhdr"}, false, [](const std::string& h) { return startsWith(h, "NRRD000"); },
               [](const std::string& p, const LoadOptions&) { return wrap(readNrrd(p)); },
               [](const Volume& v, const std::string& p) { writeNrrd(v, p, {.gzip = true}); }, "teem"});
  r.push_back({"NIfTI", {".nii", ".nii.gz"}, false,
               [](const std::string& h) { return isNifti1(h) || isNifti2(h); },
               [](const std::string& p, const LoadOptions&) { return readAnyNifti(p); },
               [](const Volume& v, const std::string& p) { writeNifti(v, p); },
               "niftilib (NIfTI-1), VTK (NIfTI-2)"});
  r.push_back({"MetaImage", {".mhd", ".mha"}, false,
               [](const std::string& h) {
                 return startsWith(h, "ObjectType") || startsWith(h, "NDims") || startsWith(h, "Comment");
               },
               [](const std::string& p, const LoadOptions&) { return wrap(readMetaImage(p)); },
               [](const Volume& v, const std::string& p) { writeMetaImage(v, p, true); }, "VTK's MetaIO"});
  r.push_back({"TIFF", {".tif", ".tiff"}, true, isTiff,
               [](const std::string& p, const LoadOptions&) { return wrap(readTiff(p)); },
               [](const Volume& v, const std::string& p) { writeTiff(v, p); }, "libtiff"});
  r.push_back({"VTK image data", {".vti"}, false,
               [](const std::string& h) {
                 return startsWith(h, "<?xml") && h.find("ImageData") != std::string::npos;
               },
               [](const std::string& p, const LoadOptions&) { return wrap(readVti(p)); },
               [](const Volume& v, const std::string& p) { writeVti(v, p); }, "VTK"});
  r.push_back({"DICOM series", {".dcm"}, true, isDicom,
               [](const std::string& p, const LoadOptions& o) { return readDicomSeries(p, o.series); },
               [](const Volume& v, const std::string& p) { writeDicomSeries(v, p); }, "GDCM"});
  r.push_back({"VolPack .den", {".den"}, false, {},
               [](const std::string& p, const LoadOptions&) { return wrap(readDen(p)); },
               [](const Volume& v, const std::string& p) { writeDen(v, p); }, "tcvol"});
  r.push_back({"raw", {".raw"}, false, {},
               [](const std::string& p, const LoadOptions& o) { return wrap(readRaw(p, o.raw)); },
               [](const Volume& v, const std::string& p) { writeRaw(v, p); }, "tcvol"});
  return r;
}

std::string listOf(bool writable) {
  std::string out;
  for (const auto& f : formatRegistry()) {
    if (writable && !f.write) continue;
    if (!out.empty()) out += ", ";
    out += f.name + " (";
    bool first = true;
    if (f.readsFolders && !writable) { out += "folder"; first = false; }
    if (f.name == "DICOM series" && writable) { out += "folder"; first = false; }
    for (const auto& e : f.extensions) {
      if (f.name == "DICOM series" && writable) break;
      out += (first ? "" : " ") + e;
      first = false;
    }
    out += ")";
  }
  return out;
}

}  // namespace

const std::vector<FormatEntry>& formatRegistry() {
  static const std::vector<FormatEntry> r = makeRegistry();
  return r;
}

const FormatEntry* formatByExtension(const std::string& path) {
  const std::string name = lower(fs::path(path).filename().string());
  const FormatEntry* best = nullptr;
  std::size_t bestLen = 0;
  for (const auto& f : formatRegistry())
    for (const auto& e : f.extensions)
      if (name.size() > e.size() && name.ends_with(e) && e.size() > bestLen) {
        best = &f;
        bestLen = e.size();
      }
  return best;
}

const FormatEntry& formatFor(const std::string& path, const LoadOptions& opts) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) io_detail::requireReadableFile(path);  // "cannot open 'PATH': ..."
  const std::string known = "the formats are " + formatListText() + ", or a raw file with --dims and --type";
  if (fs::is_directory(st)) {
    // The first file (in name order) that a folder reader's probe accepts decides.
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(path, ec))
      if (e.is_regular_file()) files.push_back(e.path());
    if (ec) throw Error("cannot read folder '" + path + "': " + ec.message());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const std::string h = headOf(file.string(), false);
      for (const auto& f : formatRegistry())
        if (f.readsFolders && f.probe && f.probe(h)) return f;
    }
    throw Error("cannot read folder '" + path + "': it holds no DICOM or TIFF slice file (" + known + ")");
  }
  // Past folders only regular files: a FIFO blocks in open(), a device never ends.
  io_detail::requireReadableFile(path);
  if (const FormatEntry* f = formatByExtension(path)) return *f;
  if (opts.raw.dims) {
    for (const auto& f : formatRegistry())
      if (f.name == "raw") return f;
  }
  const std::string h = headOf(path, false);
  for (const auto& f : formatRegistry())
    if (f.probe && f.probe(h)) return f;
  throw Error("cannot read '" + path + "': unknown file format (" + known + ")");
}

const FormatEntry& writerFor(const std::string& path) {
  const FormatEntry* f = formatByExtension(path);
  std::error_code ec;
  if (!f && (fs::is_directory(path, ec) || path.ends_with("/") || fs::path(path).extension().empty())) {
    for (const auto& e : formatRegistry())
      if (e.name == "DICOM series") return e;
  }
  if (!f || !f->write)
    throw Error("cannot write '" + path + "': no writer for this name (writable: " + writableFormatListText() +
                "; a name without extension writes a DICOM series folder)");
  if (f->name == "DICOM series")
    throw Error("cannot write '" + path + "': a DICOM series is written as a folder: give a name without extension");
  return *f;
}

std::string formatListText() { return listOf(false); }
std::string writableFormatListText() { return listOf(true); }

std::string stripFormatExtension(const std::string& name) {
  const std::string l = lower(name);
  std::size_t best = 0;
  for (const auto& f : formatRegistry())
    for (const auto& e : f.extensions)
      if (l.size() > e.size() && l.ends_with(e)) best = std::max(best, e.size());
  return name.substr(0, name.size() - best);
}

}  // namespace tcvol
