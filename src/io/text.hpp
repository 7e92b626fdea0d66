// SPDX-License-Identifier: LGPL-3.0-or-later
// Text that goes into JSON and XML output.
#ifndef PONYX_IO_TEXT_HPP
#define PONYX_IO_TEXT_HPP

#include <ponyx/export.hpp>

#include <string>
#include <string_view>

PONYX_BEGIN_EXPORTS
namespace ponyx::internal {

/// Appends the four characters \xHH (lower-case hex) for a byte that the
/// output format cannot hold as it is.
void append_hex_escape(std::string& out, unsigned char byte);

/// `text` with every byte that is not part of a well-formed UTF-8 sequence
/// (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF) replaced
/// by append_hex_escape; well-formed text is returned unchanged.
std::string escape_invalid_utf8(std::string_view text);

/// `text` for XML character data and attribute values: < > & " as entities,
/// control characters other than tab, newline and return (XML 1.0 cannot
/// hold them) by append_hex_escape.
std::string xml_escape(std::string_view text);

/// nlohmann's exception message without its "[json.exception...] " tag, at
/// most 300 bytes (cut at a UTF-8 boundary, marked "... (cut)"): its "last
/// read: '...'" quotes the input, up to all of it.
std::string json_error_message(const std::string& what);

}  // namespace ponyx::internal
PONYX_END_EXPORTS

#endif
