#pragma once
/// Base64 (RFC 4648 §4, with '=' padding), for binary data inlined into the viewer's HTML.

#include <string>
#include <string_view>

namespace wearlab::view {

/// The base64 text of `bytes` (standard alphabet, padded to a multiple of four characters).
std::string base64_encode(std::string_view bytes);

}  // namespace wearlab::view
