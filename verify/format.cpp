#include "verify/format.h"

#include "frontend/number_format.h"

namespace ltlc::verify {

std::string fmt(double v) { return format_significant(v, 6); }

std::string fmt_exact(double v) { return format_number(v); }

}  // namespace ltlc::verify
