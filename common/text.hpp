#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ob {

//! Byte offset of the first byte of `s` that is not part of well-formed UTF-8 (an overlong form, a
//! surrogate and a code point above U+10FFFF are not), or std::string_view::npos when all of it is.
std::size_t firstInvalidUtf8(std::string_view s);

//! Byte offset of the first control character of `s` (C0 but tab, DEL, or a UTF-8 encoded C1
//! character U+0080..U+009F), or npos. Line feed and carriage return count as control characters
//! here unless `allow_line_breaks`.
std::size_t firstControlChar(std::string_view s, bool allow_line_breaks = false);

//! `s` made safe for a one-line message: control characters (line breaks and NUL included; a tab
//! is kept) and bytes that are not UTF-8 become `\xNN`; other UTF-8 text is kept as it is.
std::string escapeForMessage(std::string_view s);

//! Throws UserError `WHERE: expected UTF-8 text without control characters, got "…"` (escaped) when
//! `s` is not such text. For text that reaches the program outside a YAML file: file names,
//! command-line flags.
void requireText(std::string_view s, const std::string& where);

}  // namespace ob
