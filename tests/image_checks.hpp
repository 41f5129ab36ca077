#pragma once
// Checks on written image files shared by the figure and report tests: PNG signature and IHDR size,
// SVG and PDF markers, no ".partial" file left behind, and a fresh scratch folder per test; PNG
// pixels (libpng) for where ink lies, SVG <text> contents for what text was written as text.
#include <gtest/gtest.h>
#include <png.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace jointload::testing {

namespace fs = std::filesystem;

inline fs::path fresh_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / "jointload_figures_test" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

inline std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct PngSize {
  bool valid = false;
  std::uint32_t width = 0, height = 0;
};

inline std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// PNG signature, then the IHDR chunk first (length 13) with width and height.
inline PngSize png_size(const fs::path& file) {
  const std::string bytes = file_bytes(file);
  PngSize size;
  if (bytes.size() < 33 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return size;
  if (big_endian(bytes, 8) != 13 || bytes.compare(12, 4, "IHDR") != 0) return size;
  size.width = big_endian(bytes, 16);
  size.height = big_endian(bytes, 20);
  size.valid = bytes.compare(bytes.size() - 8, 4, "IEND") == 0;
  return size;
}

inline void expect_valid_svg(const fs::path& file) {
  const std::string text = file_bytes(file);
  EXPECT_TRUE(text.rfind("<?xml", 0) == 0 || text.rfind("<svg", 0) == 0) << file;
  EXPECT_NE(text.find("<svg"), std::string::npos) << file;
  EXPECT_NE(text.find("</svg>"), std::string::npos) << file;
}

inline void expect_valid_pdf(const fs::path& file) {
  const std::string bytes = file_bytes(file);
  EXPECT_EQ(bytes.rfind("%PDF-", 0), 0u) << file;
  EXPECT_NE(bytes.find("%%EOF", bytes.size() > 32 ? bytes.size() - 32 : 0), std::string::npos);
}

inline void expect_no_partial_files(const fs::path& folder) {
  for (const auto& entry : fs::directory_iterator(folder))
    EXPECT_NE(entry.path().extension(), ".partial") << "left behind: " << entry.path();
}

// A PNG's pixels as 8-bit grey (0 black .. 255 white), row by row; empty when unreadable.
struct GreyImage {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> grey;
  std::uint8_t at(std::uint32_t x, std::uint32_t y) const {
    return grey[static_cast<std::size_t>(y) * width + x];
  }
};

inline GreyImage read_grey_png(const fs::path& file) {
  GreyImage image;
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, file.string().c_str())) return image;
  png.format = PNG_FORMAT_GRAY;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr)) {
    png_image_free(&png);
    return image;
  }
  image.width = png.width;
  image.height = png.height;
  image.grey = std::move(pixels);
  return image;
}

// The smallest box holding every pixel darker than `threshold` in rows [row0, row1).
struct InkBox {
  bool any = false;
  std::uint32_t x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // inclusive
};

inline InkBox ink_box(const GreyImage& image, std::uint32_t row0, std::uint32_t row1,
                      std::uint8_t threshold = 160) {
  InkBox box;
  for (std::uint32_t y = row0; y < std::min(row1, image.height); ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      if (image.at(x, y) >= threshold) continue;
      if (!box.any) {
        box = {true, x, x, y, y};
        continue;
      }
      box.x0 = std::min(box.x0, x);
      box.x1 = std::max(box.x1, x);
      box.y0 = std::min(box.y0, y);
      box.y1 = std::max(box.y1, y);
    }
  return box;
}

// One <text> element of an SVG: its characters (tspans joined, character references decoded)
// and its anchor position in SVG user units (PLplot's svg device puts it in the transform).
struct SvgText {
  std::string text;
  double x = 0, y = 0;
  std::string anchor;  // text-anchor: start, middle or end (PLplot right-aligns y tick labels)
};

inline void append_utf8(std::string& out, unsigned long code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

inline std::string decode_xml_text(const std::string& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '&') {
      out += raw[i];
      continue;
    }
    const std::size_t end = raw.find(';', i);
    if (end == std::string::npos) {
      out += raw.substr(i);
      break;
    }
    const std::string entity = raw.substr(i + 1, end - i - 1);
    if (entity.rfind("#x", 0) == 0)
      append_utf8(out, std::stoul(entity.substr(2), nullptr, 16));
    else if (entity.rfind('#', 0) == 0)
      append_utf8(out, std::stoul(entity.substr(1)));
    else if (entity == "amp")
      out += '&';
    else if (entity == "lt")
      out += '<';
    else if (entity == "gt")
      out += '>';
    else if (entity == "quot")
      out += '"';
    else if (entity == "apos")
      out += '\'';
    i = end;
  }
  return out;
}

// Every <text> element of an SVG, in document order.
inline std::vector<SvgText> svg_texts(const fs::path& file) {
  const std::string svg = file_bytes(file);
  std::vector<SvgText> texts;
  std::size_t at = 0;
  while ((at = svg.find("<text", at)) != std::string::npos) {
    const std::size_t end = svg.find("</text>", at);
    if (end == std::string::npos) break;
    const std::size_t tag_end = svg.find('>', at);
    SvgText t;
    const std::string tag = svg.substr(at, tag_end - at);
    const std::size_t matrix = tag.find("matrix(");
    if (matrix != std::string::npos) {
      std::istringstream numbers(tag.substr(matrix + 7));
      double a = 0, b = 0, c = 0, d = 0;
      numbers >> a >> b >> c >> d >> t.x >> t.y;
    }
    const std::size_t anchor = tag.find("text-anchor=\"");
    if (anchor != std::string::npos)
      t.anchor = tag.substr(anchor + 13, tag.find('"', anchor + 13) - anchor - 13);
    std::string raw;
    bool in_tag = false;
    for (std::size_t i = tag_end + 1; i < end; ++i) {
      if (svg[i] == '<') in_tag = true;
      if (!in_tag) raw += svg[i];
      if (svg[i] == '>') in_tag = false;
    }
    t.text = decode_xml_text(raw);
    texts.push_back(t);
    at = end;
  }
  return texts;
}

}  // namespace jointload::testing
