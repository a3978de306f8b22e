#pragma once
// Base64 (RFC 4648, with padding): how a page carries its PNG figures inside itself.
#include <string>
#include <string_view>

namespace spreadsim::report {

std::string base64(std::string_view bytes);

}  // namespace spreadsim::report
