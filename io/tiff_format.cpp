// TIFF stacks through libtiff: a multi-page file (one page per z slice) or a folder of
// single-page slice files in name order. Grey pages of 8/16-bit unsigned, 16-bit signed or
// 32-bit float samples, any compression libtiff decodes, strips or tiles (read by
// TIFFReadEncodedStrip / TIFFReadEncodedTile). libtiff's messages are captured, not printed.
#include <tiffio.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "io/file_util.h"
#include "io/image_formats.h"

namespace tcvol {
namespace fs = std::filesystem;
namespace {

thread_local std::string tiffMessage;

void onTiffError(const char*, const char* fmt, va_list ap) {
  char buf[512];
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  if (tiffMessage.empty()) tiffMessage = buf;
}
void onTiffWarning(const char*, const char*, va_list) {}

struct TiffCloser {
  void operator()(TIFF* t) const { if (t) TIFFClose(t); }
};
using TiffPtr = std::unique_ptr<TIFF, TiffCloser>;

TiffPtr openTiff(const std::string& path, const char* mode, const std::string& what) {
  TIFFSetErrorHandler(onTiffError);
  TIFFSetWarningHandler(onTiffWarning);
  tiffMessage.clear();
  TiffPtr t(TIFFOpen(path.c_str(), mode));
  if (!t) throw Error(what + (tiffMessage.empty() ? "libtiff cannot open it" : tiffMessage));
  return t;
}

struct Page {
  std::uint32_t w = 0, h = 0;
  VoxelType type = VoxelType::U8;
  glm::dvec2 spacing{1.0, 1.0};
};

Page pageInfo(TIFF* t, const std::string& what) {
  Page p;
  std::uint16_t spp = 1, bits = 1, fmt = SAMPLEFORMAT_UINT, photo = PHOTOMETRIC_MINISBLACK;
  if (!TIFFGetField(t, TIFFTAG_IMAGEWIDTH, &p.w) || !TIFFGetField(t, TIFFTAG_IMAGELENGTH, &p.h) || p.w < 1 || p.h < 1)
    throw Error(what + "a page has no usable width/height");
  TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLESPERPIXEL, &spp);
  TIFFGetFieldDefaulted(t, TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLEFORMAT, &fmt);
  TIFFGetField(t, TIFFTAG_PHOTOMETRIC, &photo);
  if (spp != 1) throw Error(what + std::to_string(spp) + " samples per pixel; grey pages (1 sample) are read");
  if (photo != PHOTOMETRIC_MINISBLACK && photo != PHOTOMETRIC_MINISWHITE)
    throw Error(what + "photometric interpretation " + std::to_string(photo) + "; grey pages are read");
  if (bits == 8 && fmt == SAMPLEFORMAT_UINT) p.type = VoxelType::U8;
  else if (bits == 16 && fmt == SAMPLEFORMAT_UINT) p.type = VoxelType::U16;
  else if (bits == 16 && fmt == SAMPLEFORMAT_INT) p.type = VoxelType::I16;
  else if (bits == 32 && fmt == SAMPLEFORMAT_IEEEFP) p.type = VoxelType::F32;
  else
    throw Error(what + std::to_string(bits) + "-bit samples of format " + std::to_string(fmt) +
                " are not supported (8/16-bit unsigned, 16-bit signed, 32-bit float)");
  float xr = 0, yr = 0;
  std::uint16_t unit = RESUNIT_NONE;
  TIFFGetFieldDefaulted(t, TIFFTAG_RESOLUTIONUNIT, &unit);
  const double mm = unit == RESUNIT_CENTIMETER ? 10.0 : unit == RESUNIT_INCH ? 25.4 : 0.0;
  if (mm > 0 && TIFFGetField(t, TIFFTAG_XRESOLUTION, &xr) && TIFFGetField(t, TIFFTAG_YRESOLUTION, &yr) &&
      std::isfinite(xr) && std::isfinite(yr) && xr > 0 && yr > 0)
    p.spacing = {mm / xr, mm / yr};
  return p;
}

// Reads the current page into `dst` (w*h samples, rows top to bottom as j = 0, 1, ...).
void readPage(TIFF* t, const Page& p, std::uint8_t* dst, const std::string& what) {
  const std::size_t es = voxelTypeSize(p.type);
  const std::size_t row = static_cast<std::size_t>(p.w) * es;
  tiffMessage.clear();
  if (TIFFIsTiled(t)) {
    std::uint32_t tw = 0, th = 0;
    TIFFGetField(t, TIFFTAG_TILEWIDTH, &tw);
    TIFFGetField(t, TIFFTAG_TILELENGTH, &th);
    if (tw < 1 || th < 1) throw Error(what + "invalid tile size");
    std::vector<std::uint8_t> tile(static_cast<std::size_t>(TIFFTileSize(t)));
    if (tile.size() < static_cast<std::size_t>(tw) * th * es) throw Error(what + "invalid tile size");
    for (std::uint32_t y = 0; y < p.h; y += th)
      for (std::uint32_t x = 0; x < p.w; x += tw) {
        if (TIFFReadEncodedTile(t, TIFFComputeTile(t, x, y, 0, 0), tile.data(), static_cast<tmsize_t>(tile.size())) < 0)
          throw Error(what + "cannot read a tile: " + (tiffMessage.empty() ? "truncated or corrupt" : tiffMessage));
        for (std::uint32_t yy = 0; yy < th && y + yy < p.h; ++yy)
          std::memcpy(dst + (y + yy) * row + x * es, tile.data() + yy * tw * es, std::min(tw, p.w - x) * es);
      }
  } else {
    std::uint32_t rps = p.h;
    TIFFGetFieldDefaulted(t, TIFFTAG_ROWSPERSTRIP, &rps);
    rps = std::clamp<std::uint32_t>(rps, 1, p.h);
    for (std::uint32_t y = 0; y < p.h; y += rps) {
      const std::uint32_t rows = std::min(rps, p.h - y);
      const tmsize_t want = static_cast<tmsize_t>(rows * row);
      tmsize_t got = TIFFReadEncodedStrip(t, TIFFComputeStrip(t, y, 0), dst + y * row, want);
      if (got != want)
        throw Error(what + "cannot read the pixels (" +
                    (tiffMessage.empty() ? std::string("truncated or corrupt") : tiffMessage) + ")");
    }
  }
}

std::vector<std::string> sliceFiles(const std::string& folder) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".tif" || ext == ".tiff") files.push_back(e.path().string());
  }
  // Name order, with runs of digits compared as numbers (slice2 before slice10).
  auto key = [](const std::string& s) {
    std::string k;
    for (std::size_t i = 0; i < s.size();) {
      if (std::isdigit(static_cast<unsigned char>(s[i]))) {
        std::size_t j = i;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
        std::string d = s.substr(i, j - i);
        d.erase(0, std::min(d.find_first_not_of('0'), d.size() - 1));
        k += std::string(20 - std::min<std::size_t>(20, d.size()), '0') + d;
        i = j;
      } else {
        k += s[i++];
      }
    }
    return k;
  };
  std::sort(files.begin(), files.end(), [&](const std::string& a, const std::string& b) { return key(a) < key(b); });
  return files;
}

}  // namespace

Volume readTiff(const std::string& path) {
  const bool folder = fs::is_directory(path);
  if (!folder) io_detail::requireReadableFile(path);
  const std::string what = "cannot read TIFF '" + path + "': ";
  std::vector<std::string> files = folder ? sliceFiles(path) : std::vector<std::string>{path};
  if (files.empty()) throw Error(what + "no .tif or .tiff file in the folder");

  // Pass 1: every page's size and type, before allocating.
  Page first;
  std::int64_t pages = 0;
  for (const auto& f : files) {
    const std::string fw = folder ? what + "'" + fs::path(f).filename().string() + "': " : what;
    TiffPtr t = openTiff(f, "r", fw);
    int inFile = 0;
    do {
      Page p = pageInfo(t.get(), fw);
      if (pages == 0) first = p;
      else if (p.w != first.w || p.h != first.h || p.type != first.type)
        throw Error(fw + "page " + std::to_string(pages + 1) + " is " + std::to_string(p.w) + "x" +
                    std::to_string(p.h) + " " + voxelTypeName(p.type) + ", the first is " + std::to_string(first.w) +
                    "x" + std::to_string(first.h) + " " + voxelTypeName(first.type) + " (mixed page sizes or types)");
      ++pages;
      ++inFile;
    } while (TIFFReadDirectory(t.get()));
    if (!tiffMessage.empty())  // a directory that cannot be read: truncated or corrupt
      throw Error(fw + "after page " + std::to_string(pages) + ": " + tiffMessage);
    if (folder && inFile != 1)
      throw Error(fw + "has " + std::to_string(inFile) + " pages; a folder of slices needs one page per file");
  }
  const Dims dims{first.w, first.h, pages};
  try {
    checkedVolumeBytes(dims, voxelTypeSize(first.type));
  } catch (const Error& e) {
    throw Error(what + e.what());
  }
  Volume vol(first.type, dims, {first.spacing.x, first.spacing.y, 1.0});
  const std::size_t slice = static_cast<std::size_t>(first.w) * first.h * voxelTypeSize(first.type);
  std::int64_t k = 0;
  for (const auto& f : files) {
    const std::string fw = folder ? what + "'" + fs::path(f).filename().string() + "': " : what;
    TiffPtr t = openTiff(f, "r", fw);
    do {
      if (k >= pages) throw Error(what + "the file changed while it was read");
      readPage(t.get(), first, vol.bytes() + static_cast<std::size_t>(k) * slice, fw);
      ++k;
    } while (TIFFReadDirectory(t.get()));
  }
  vol.updateStatistics();
  return vol;
}

void writeTiff(const Volume& vol, const std::string& path, bool deflate) {
  const std::string what = "cannot write TIFF '" + path + "': ";
  if (vol.voxelCount() == 0) throw Error(what + "the volume is empty");
  if (vol.nx() > 0xffffffffLL || vol.ny() > 0xffffffffLL) throw Error(what + "slices too large");
  const bool big = vol.byteCount() > (std::size_t(1) << 31) * 3 / 2;  // BigTIFF past ~3 GiB of pixels
  TiffPtr t = openTiff(path, big ? "w8" : "w", what);
  const std::size_t es = voxelTypeSize(vol.type());
  const std::size_t row = static_cast<std::size_t>(vol.nx()) * es;
  std::uint16_t fmt = vol.type() == VoxelType::F32 ? SAMPLEFORMAT_IEEEFP
                      : vol.type() == VoxelType::I16 ? SAMPLEFORMAT_INT : SAMPLEFORMAT_UINT;
  for (std::int64_t k = 0; k < vol.nz(); ++k) {
    TIFFSetField(t.get(), TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(vol.nx()));
    TIFFSetField(t.get(), TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(vol.ny()));
    TIFFSetField(t.get(), TIFFTAG_SAMPLESPERPIXEL, 1);
    TIFFSetField(t.get(), TIFFTAG_BITSPERSAMPLE, static_cast<int>(es * 8));
    TIFFSetField(t.get(), TIFFTAG_SAMPLEFORMAT, fmt);
    TIFFSetField(t.get(), TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
    TIFFSetField(t.get(), TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
    TIFFSetField(t.get(), TIFFTAG_COMPRESSION, deflate ? COMPRESSION_ADOBE_DEFLATE : COMPRESSION_NONE);
    TIFFSetField(t.get(), TIFFTAG_ROWSPERSTRIP, TIFFDefaultStripSize(t.get(), 0));
    TIFFSetField(t.get(), TIFFTAG_RESOLUTIONUNIT, RESUNIT_CENTIMETER);
    TIFFSetField(t.get(), TIFFTAG_XRESOLUTION, static_cast<float>(10.0 / vol.spacing().x));
    TIFFSetField(t.get(), TIFFTAG_YRESOLUTION, static_cast<float>(10.0 / vol.spacing().y));
    if (vol.nz() > 1) {
      TIFFSetField(t.get(), TIFFTAG_SUBFILETYPE, FILETYPE_PAGE);
      TIFFSetField(t.get(), TIFFTAG_PAGENUMBER, static_cast<std::uint16_t>(std::min<std::int64_t>(k, 65535)),
                   static_cast<std::uint16_t>(std::min<std::int64_t>(vol.nz(), 65535)));
    }
    const std::uint8_t* slice = vol.bytes() + static_cast<std::size_t>(k) * row * static_cast<std::size_t>(vol.ny());
    std::vector<std::uint8_t> line(row);
    for (std::int64_t j = 0; j < vol.ny(); ++j) {
      std::memcpy(line.data(), slice + static_cast<std::size_t>(j) * row, row);
      if (TIFFWriteScanline(t.get(), line.data(), static_cast<std::uint32_t>(j), 0) < 0)
        throw Error(what + (tiffMessage.empty() ? "write failed" : tiffMessage));
    }
    if (!TIFFWriteDirectory(t.get())) throw Error(what + (tiffMessage.empty() ? "write failed" : tiffMessage));
  }
  TIFF* raw = t.release();
  TIFFClose(raw);
  if (!tiffMessage.empty()) throw Error(what + tiffMessage);
}

}  // namespace tcvol
