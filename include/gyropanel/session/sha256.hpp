#pragma once
// SHA-256 (FIPS 180-4) of a byte string, as lowercase hex: the lesson file's fingerprint in a
// lesson's result file, so a result names the very lesson it was taken on.
#include <string>
#include <string_view>

namespace gyropanel::session {

std::string sha256_hex(std::string_view bytes);

}  // namespace gyropanel::session
