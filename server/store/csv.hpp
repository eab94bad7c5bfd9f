#pragma once
// RFC 4180 fields: a field holding a comma, a double quote, CR or LF is quoted, and its double
// quotes are doubled. Records end in CRLF.
#include <string>
#include <string_view>

namespace armd::store {

void append_csv_field(std::string& out, std::string_view field);

}  // namespace armd::store
