#pragma once
// The HTTP status of a domain error, by its code (docs/rest.md "Conventions"): conflicts 409,
// unknown things 404, bad parameters 400, a device that does not answer 503, storage 500, and
// anything else the arm cannot honour 422.
#include <string_view>

#include "api/response.hpp"
#include "common/result.hpp"

namespace armd::routes {

unsigned status_for(std::string_view code);
api::Response domain_error(const Error& error);

}  // namespace armd::routes
