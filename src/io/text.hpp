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

}  // namespace ponyx::internal
PONYX_END_EXPORTS

#endif
