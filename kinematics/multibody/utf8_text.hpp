#pragma once
// UTF-8 validity, byte by byte: what scene errors, the scene reader and JSON output use to
// keep every byte they print valid UTF-8 (escaping or refusing the rest).

#include <cstddef>
#include <string_view>

namespace kinviz {

/// The length (1 to 4) of the valid UTF-8 sequence that starts at byte i of text, or 0 when the
/// bytes there are none: a stray continuation byte, an overlong form, a surrogate, a code point
/// past U+10FFFF, a sequence cut short, or i past the end.
std::size_t utf8SequenceLength(std::string_view text, std::size_t i);

/// The byte offset of the first byte of text that does not start a valid UTF-8 sequence, or
/// text.size() when all of it is valid.
std::size_t firstInvalidUtf8(std::string_view text);

}  // namespace kinviz
