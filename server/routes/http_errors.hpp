#pragma once
// The HTTP status of a domain error, by its code (docs/rest.md "Conventions"): conflicts 409,
// unknown things 404, bad parameters 400, a device that does not answer 503, storage 500, and
// anything else the arm cannot honour 422.
#include <string_view>
#include <vector>

#include "api/router.hpp"

#include "api/response.hpp"
#include "common/result.hpp"

namespace armd::routes {

unsigned status_for(std::string_view code);
api::Response domain_error(const Error& error);

// The answers of a route that moves the arm besides success: a motion or job in the way (409),
// a target or link the arm cannot honour (422, the firmware's own codes included), no reply (503).
std::vector<api::ErrorSpec> motion_errors();
// `errors` followed by `more`.
std::vector<api::ErrorSpec> with(std::vector<api::ErrorSpec> errors, std::initializer_list<api::ErrorSpec> more);

}  // namespace armd::routes
