#pragma once
// The history's query string (docs/rest.md): from, to (ISO 8601 UTC), class, mode, job,
// min_height_mm, max_height_mm, outcome, order (asc, desc, time, height, height_asc, ...),
// limit, offset, bin_mm. Empty parameters count as absent, as the page sends every field.
#include "api/request_context.hpp"
#include "common/result.hpp"
#include "store/filter.hpp"

namespace armd::routes {

// Error "invalid_request" naming the parameter.
Result<store::ObjectFilter> object_filter(const api::RequestContext& ctx);
Result<store::Ordering> object_ordering(const api::RequestContext& ctx);
Result<store::ObjectQuery> object_query(const api::RequestContext& ctx);

}  // namespace armd::routes
