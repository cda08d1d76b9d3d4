#pragma once
/// \file
/// SHA-256 (FIPS 180-4) of a byte string, for the provenance block of
/// generated code (the spec's hash).  Small and dependency-free.

#include <string>
#include <string_view>

namespace ltlc::synthesis {

/// Lower-case hexadecimal SHA-256 digest of `bytes` (64 characters).
std::string sha256_hex(std::string_view bytes);

}  // namespace ltlc::synthesis
