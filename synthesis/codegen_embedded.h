#pragma once
/// \file
/// The checked-in runtime files that `ltlc codegen` copies verbatim into what it
/// generates (compiled in by cmake/LtlcEmbed.cmake, so the binary needs no data files).

#include <string_view>

namespace ltlc::synthesis::codegen {

/// runtime/ltlc_runtime.h: the laws (Δ stepping, φ, blending, fading, secondary laws,
/// observers), shared with ltlc's control library.
std::string_view runtime_header_text();
/// runtime/ltlc_task_api.inc: the generated header's API over its tables.
std::string_view task_api_text();
/// runtime/ltlc_selftest.inc: the self test's program over its expected answers.
std::string_view selftest_text();

}  // namespace ltlc::synthesis::codegen
