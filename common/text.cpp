#include "common/text.hpp"

#include <cstdint>
#include <cstdio>

#include "common/error.hpp"

namespace ob {
namespace {

//! Length of the well-formed UTF-8 sequence at `s[i]` (1..4), 0 when there is none (RFC 3629).
std::size_t sequenceLength(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // no overlong 3-byte form
    if (c == 0xED) hi = 0x9F;  // no UTF-16 surrogate
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;  // no overlong 4-byte form
    if (c == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(1) < lo || b(1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (b(k) < 0x80 || b(k) > 0xBF) return 0;
  }
  return n;
}

bool isControlAt(std::string_view s, std::size_t i, std::size_t len, bool allow_line_breaks) {
  const auto c = static_cast<unsigned char>(s[i]);
  if (len == 1) {
    if (c == '\t') return false;
    if (allow_line_breaks && (c == '\n' || c == '\r')) return false;
    return c < 0x20 || c == 0x7F;
  }
  // U+0080..U+009F are C2 80..C2 9F.
  return len == 2 && c == 0xC2 && static_cast<unsigned char>(s[i + 1]) <= 0x9F;
}

std::string hexByte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02x", c);
  return buf;
}

}  // namespace

std::size_t firstInvalidUtf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = sequenceLength(s, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

std::size_t firstControlChar(std::string_view s, bool allow_line_breaks) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = sequenceLength(s, i);
    if (n == 0) {
      ++i;
      continue;
    }
    if (isControlAt(s, i, n, allow_line_breaks)) return i;
    i += n;
  }
  return std::string_view::npos;
}

std::string escapeForMessage(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = sequenceLength(s, i);
    if (n == 0 || isControlAt(s, i, n, false)) {
      for (std::size_t k = 0; k < (n == 0 ? 1 : n); ++k) out += hexByte(static_cast<unsigned char>(s[i + k]));
      i += n == 0 ? 1 : n;
      continue;
    }
    out.append(s.substr(i, n));
    i += n;
  }
  return out;
}

void requireText(std::string_view s, const std::string& where) {
  if (firstInvalidUtf8(s) == std::string_view::npos && firstControlChar(s) == std::string_view::npos) return;
  throw UserError(where + ": expected UTF-8 text without control characters, got \"" + escapeForMessage(s) +
                  "\"");
}

}  // namespace ob
