#include "core/io/pgm.h"

#include <algorithm>
#include <cctype>
#include <limits>

namespace slamr {
namespace {

constexpr long long kMaxSide = 1 << 16;

// Header tokens are separated by whitespace; '#' starts a comment that runs to the end of the line.
class HeaderScanner {
 public:
  explicit HeaderScanner(std::string_view bytes) : m_bytes(bytes) {}
  bool integer(long long& out) {
    skipSpaceAndComments();
    std::size_t start = m_pos;
    long long value = 0;
    while (m_pos < m_bytes.size() && std::isdigit(static_cast<unsigned char>(m_bytes[m_pos]))) {
      value = value * 10 + (m_bytes[m_pos] - '0');
      if (value > std::numeric_limits<int>::max()) return false;
      ++m_pos;
    }
    out = value;
    return m_pos > start;
  }
  // Exactly one whitespace byte separates the header from the raster.
  bool singleSpace() {
    if (m_pos >= m_bytes.size() || !std::isspace(static_cast<unsigned char>(m_bytes[m_pos]))) return false;
    ++m_pos;
    return true;
  }
  std::size_t position() const { return m_pos; }

 private:
  void skipSpaceAndComments() {
    while (m_pos < m_bytes.size()) {
      const char c = m_bytes[m_pos];
      if (c == '#') {
        while (m_pos < m_bytes.size() && m_bytes[m_pos] != '\n') ++m_pos;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++m_pos;
      } else {
        break;
      }
    }
  }
  std::string_view m_bytes;
  std::size_t m_pos = 2;
};

std::string at(const std::string& source, std::size_t offset) {
  return source + " (byte " + std::to_string(offset) + ")";
}

}  // namespace

std::string encodePgm(const cv::Mat& grey, std::string_view comment) {
  if (grey.empty() || grey.type() != CV_8UC1) return {};
  std::string out = "P5\n";
  if (!comment.empty()) out += "# " + std::string(comment) + "\n";
  out += std::to_string(grey.cols) + " " + std::to_string(grey.rows) + "\n255\n";
  out.reserve(out.size() + static_cast<std::size_t>(grey.cols) * static_cast<std::size_t>(grey.rows));
  for (int row = 0; row < grey.rows; ++row) out.append(grey.ptr<char>(row), static_cast<std::size_t>(grey.cols));
  return out;
}

Result<cv::Mat> decodePgm(std::string_view bytes, const std::string& source) {
  if (bytes.size() < 2 || bytes[0] != 'P') return makeError(source + ": not a PGM file (no 'P' magic)");
  if (bytes[1] != '5') return makeError(source + ": PGM type P" + std::string(1, bytes[1]) + " not supported (need binary P5)");
  HeaderScanner header(bytes);
  long long width = 0, height = 0, maxval = 0;
  if (!header.integer(width) || !header.integer(height) || !header.integer(maxval))
    return makeError(at(source, header.position()) + ": bad PGM header");
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide)
    return makeError(source + ": PGM size " + std::to_string(width) + "x" + std::to_string(height) + " out of range");
  if (maxval <= 0 || maxval > 255) return makeError(source + ": PGM maxval " + std::to_string(maxval) + " not supported (need 1..255)");
  if (!header.singleSpace()) return makeError(at(source, header.position()) + ": no whitespace after the PGM header");
  const std::size_t start = header.position();
  const std::size_t need = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (bytes.size() - start < need)
    return makeError(source + ": PGM raster truncated: " + std::to_string(bytes.size() - start) + " of " + std::to_string(need) + " bytes");
  cv::Mat grey(static_cast<int>(height), static_cast<int>(width), CV_8UC1);
  for (int row = 0; row < grey.rows; ++row) {
    const auto* in = reinterpret_cast<const unsigned char*>(bytes.data() + start + static_cast<std::size_t>(row) * static_cast<std::size_t>(width));
    auto* out = grey.ptr<unsigned char>(row);
    for (int col = 0; col < grey.cols; ++col) {
      const unsigned v = std::min<unsigned>(in[col], static_cast<unsigned>(maxval));
      out[col] = static_cast<unsigned char>(maxval == 255 ? v : (v * 255u + static_cast<unsigned>(maxval) / 2u) / static_cast<unsigned>(maxval));
    }
  }
  return grey;
}

}  // namespace slamr
